#pragma once
// Output paths checked before a run starts: a path that cannot be written is the user's input,
// reported with the option that named it, not an I/O failure found after minutes of simulation.
#include <filesystem>
#include <string>

namespace pushsim::engine {

/// Makes `dir` (and its parents) when missing and checks that a file can be created in it.
/// `option` names the command-line option in messages ("--out").
/// @throws std::invalid_argument "OPTION: 'dir': why" when `dir` is empty, exists and is not a
/// folder, cannot be made (under a file, in /proc, a name too long) or is not writable.
void prepareOutputFolder(const std::filesystem::path& dir, const std::string& option);

/// Checks that `file` can be written atomically (engine/log/atomic_file.hpp): it is not an
/// existing folder, device or FIFO, and its folder, made when missing, takes a new file of
/// its temporary's name. @throws std::invalid_argument "OPTION: 'file': why".
void prepareOutputFile(const std::filesystem::path& file, const std::string& option);

}  // namespace pushsim::engine
