#pragma once
// Content digests of the files scenarios read, computed once per file: a sweep loads its
// scenario once per case, and hashing the robot's meshes again each time cost 1.4 ms of a
// 5 ms load. A file is hashed again when its size or modification time changes.
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace pushsim::engine {

/// FNV-1a of bytes, continuing from `hash` (start: kFnvOffset).
inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
std::uint64_t fnv1a(std::uint64_t hash, const std::string& bytes);

/// Thread-safe: the workers of a sweep share one.
class FileDigestCache {
 public:
  /// FNV-1a of the file's bytes (of nothing, if it cannot be read: the loader reports that).
  std::uint64_t digest(const std::string& path);

 private:
  struct Entry {
    std::uintmax_t size = 0;
    std::filesystem::file_time_type mtime;
    std::uint64_t digest = 0;
  };
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace pushsim::engine
