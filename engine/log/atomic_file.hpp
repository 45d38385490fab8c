#pragma once
// Atomic output files: a killed run never leaves a half-written file that looks complete.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace pushsim::engine {

/// Refuses an output path that exists and is not a regular file (a folder, a device such as
/// /dev/full, a FIFO): renaming over it would replace the node, not write into it.
/// @throws std::invalid_argument naming the path.
void requireReplaceableOutput(const std::filesystem::path& path);

/// The hidden name in the same folder under which an atomic output is written before the
/// rename: ".NAME.tmp.PID".
std::filesystem::path atomicTemporaryPath(const std::filesystem::path& path);

/// Writes `contents` to `path` through a temporary file in the same folder, then renames it
/// over `path` (rename is atomic on POSIX file systems).
/// @throws std::runtime_error naming the path when the folder is not writable.
void writeFileAtomic(const std::filesystem::path& path, std::string_view contents);

/// A file written in pieces that appears under its final name only on commit().
/// If the object is destroyed before commit(), the temporary file is removed.
/// @throws std::invalid_argument (requireReplaceableOutput) before creating anything.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  /// Flushes, fsyncs and renames into place. @throws std::runtime_error on I/O failure.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  std::FILE* file_ = nullptr;
};

}  // namespace pushsim::engine
