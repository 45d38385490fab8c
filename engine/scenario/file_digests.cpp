#include "engine/scenario/file_digests.hpp"

#include <fstream>
#include <sstream>

namespace pushsim::engine {

std::uint64_t fnv1a(std::uint64_t hash, const std::string& bytes) {
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

std::uint64_t FileDigestCache::digest(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::filesystem::file_time_type mtime = std::filesystem::last_write_time(path, ec);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(path);
    if (!ec && it != entries_.end() && it->second.size == size && it->second.mtime == mtime) return it->second.digest;
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::uint64_t d = fnv1a(kFnvOffset, text.str());
  if (!ec) {
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_[path] = Entry{size, mtime, d};
  }
  return d;
}

}  // namespace pushsim::engine
