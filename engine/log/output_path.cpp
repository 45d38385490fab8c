#include "engine/log/output_path.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "engine/log/atomic_file.hpp"

namespace pushsim::engine {
namespace {

[[noreturn]] void refuse(const std::string& option, const std::filesystem::path& path, const std::string& why) {
  throw std::invalid_argument(option + ": '" + path.string() + "' " + why);
}

// creating the file is the only test that answers for every file system (read-only mounts,
// /proc, permissions, name length); it is removed at once. The name holds this process's id,
// so a file already there is a temporary a dead process left, which the write would replace
// too; O_NONBLOCK: a FIFO there fails instead of blocking
void requireCreatable(const std::filesystem::path& probe, const std::string& option,
                      const std::filesystem::path& shown) {
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_NONBLOCK | O_CLOEXEC, 0600);
  if (fd < 0) refuse(option, shown, std::string("cannot be written: ") + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

// `role` says what `dir` is to the user when it is not the path they gave ("the folder of x.csv")
void makeFolder(const std::filesystem::path& dir, const std::string& option, const std::string& role) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(dir, ec);
  if (std::filesystem::exists(st)) {
    if (!std::filesystem::is_directory(st)) refuse(option, dir, role + "exists and is not a folder");
    return;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) refuse(option, dir, role + "cannot be made as a folder: " + ec.message());
}

}  // namespace

void prepareOutputFolder(const std::filesystem::path& dir, const std::string& option) {
  if (dir.empty()) throw std::invalid_argument(option + ": an output folder is required, got an empty path");
  makeFolder(dir, option, "");
  requireCreatable(dir / (".pushsim-probe." + std::to_string(::getpid())), option, dir);
}

void prepareOutputFile(const std::filesystem::path& file, const std::string& option) {
  if (file.empty()) throw std::invalid_argument(option + ": an output file is required, got an empty path");
  try {
    requireReplaceableOutput(file);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + ": " + e.what());
  }
  if (!file.has_filename()) refuse(option, file, "names a folder, not a file");
  if (file.has_parent_path()) makeFolder(file.parent_path(), option, "(the folder of '" + file.filename().string() + "') ");
  requireCreatable(atomicTemporaryPath(file), option, file);
}

}  // namespace pushsim::engine
