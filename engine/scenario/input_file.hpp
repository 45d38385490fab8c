#pragma once
// Reading an input file (a scenario, a posture file, a push CSV) only when it is a regular file
// of a sane size: a FIFO would block for ever and /dev/zero would be read until memory runs out.
#include <cstdint>
#include <string>

namespace pushsim::engine {

/// The whole file as text. @throws ScenarioError naming the file and the kind of input when
/// it does not exist, is not a regular file (a folder, device, FIFO), is larger than
/// max_bytes, or cannot be read.
std::string readInputFile(const std::string& path, const std::string& what,
                          std::uintmax_t max_bytes = 64u << 20);

}  // namespace pushsim::engine
