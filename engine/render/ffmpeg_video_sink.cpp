#include "engine/render/ffmpeg_video_sink.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/log/atomic_file.hpp"
#include <system_error>
#include <vector>

extern char** environ;

namespace pushsim::engine {
namespace {

std::string formatFps(double fps) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", fps);
  return buffer;
}

}  // namespace

FfmpegVideoSink::FfmpegVideoSink(std::filesystem::path output, const FfmpegVideoDef& def)
    : output_(std::move(output)), def_(def) {
  if (def_.width <= 0 || def_.height <= 0 || def_.width % 2 != 0 || def_.height % 2 != 0) {
    throw std::invalid_argument("FfmpegVideoDef: video size " + std::to_string(def_.width) + "x" +
                                std::to_string(def_.height) +
                                " must be positive and even (H.264 yuv420p)");
  }
  if (!std::isfinite(def_.fps) || def_.fps <= 0.0) {
    throw std::invalid_argument("FfmpegVideoDef: fps must be finite and > 0");
  }
  if (def_.crf < 0 || def_.crf > 51) {
    throw std::invalid_argument("FfmpegVideoDef: crf must be in [0, 51]");
  }
  requireReplaceableOutput(output_);
  const std::filesystem::path folder =
      output_.parent_path().empty() ? std::filesystem::path(".") : output_.parent_path();
  if (!std::filesystem::is_directory(folder)) {
    throw std::runtime_error("cannot write video '" + output_.string() + "': folder '" +
                             folder.string() + "' does not exist");
  }
  // the name of an atomic file's temporary, which the command checked before the run
  temporary_ = atomicTemporaryPath(folder / output_.filename());

  // a socket instead of a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE instead of
  // killing this process with SIGPIPE, without touching process-wide signal handling
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw std::runtime_error(std::string("cannot create a stream for ffmpeg: ") +
                             std::strerror(errno));
  }
  log_ = std::tmpfile();
  if (log_ == nullptr) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot create ffmpeg's log file: ") +
                             std::strerror(errno));
  }
  ::fcntl(::fileno(log_), F_SETFD, FD_CLOEXEC);

  const std::string size = std::to_string(def_.width) + "x" + std::to_string(def_.height);
  const std::string fps = formatFps(def_.fps);
  const std::string crf = std::to_string(def_.crf);
  const std::string temporary = temporary_.string();
  std::vector<std::string> args = {def_.program, "-hide_banner", "-loglevel", "error", "-nostdin",
                                   "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size",
                                   size, "-framerate", fps, "-i", "pipe:0", "-an", "-c:v",
                                   "libx264", "-preset", def_.preset, "-crf", crf, "-pix_fmt",
                                   "yuv420p", "-movflags", "+faststart", "-f", "mp4", temporary};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, ::fileno(log_), STDERR_FILENO);
  // its own process group: a Ctrl-C (or a signal to our group) stops pushsim, which then closes
  // the pipe so that ffmpeg finishes a video that plays; sent to ffmpeg too it left none
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const int spawn_error = ::posix_spawnp(&pid_, def_.program.c_str(), &actions, &attributes,
                                         argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawn_error != 0) {
    ::close(fds[0]);
    std::fclose(log_);
    log_ = nullptr;
    pid_ = -1;
    throw std::runtime_error("cannot start '" + def_.program + "' to write video '" +
                             output_.string() + "': " + std::strerror(spawn_error) +
                             (spawn_error == ENOENT ? " (install the Debian package ffmpeg)" : ""));
  }
  stream_fd_ = fds[0];
}

FfmpegVideoSink::~FfmpegVideoSink() {
  if (stream_fd_ >= 0) ::close(stream_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    waitForExit();
  }
  if (log_ != nullptr) std::fclose(log_);
  if (!finished_) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

int FfmpegVideoSink::waitForExit() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      status = -1;
      break;
    }
  }
  pid_ = -1;
  return status;
}

std::string FfmpegVideoSink::readLog() {
  if (log_ == nullptr) return {};
  std::fflush(log_);
  std::rewind(log_);
  std::string text;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, log_)) > 0) text.append(buffer, n);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  // the first lines name the cause; a long log would bury it
  if (text.size() > 2000) text.resize(2000);
  return text;
}

void FfmpegVideoSink::failWithLog(const std::string& what, int status) {
  std::string message = "ffmpeg failed to write video '" + output_.string() + "': " + what;
  if (WIFEXITED(status)) {
    message += " (exit code " + std::to_string(WEXITSTATUS(status)) + ")";
  } else if (WIFSIGNALED(status)) {
    message += " (killed by signal " + std::to_string(WTERMSIG(status)) + ")";
  }
  const std::string log = readLog();
  if (!log.empty()) message += ":\n" + log;
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
  throw std::runtime_error(message);
}

void FfmpegVideoSink::write(const ImageRgb8& frame) {
  if (frame.width != def_.width || frame.height != def_.height ||
      frame.rgb.size() != static_cast<std::size_t>(frame.width) * frame.height * 3) {
    throw std::invalid_argument("FfmpegVideoSink: frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " px for a video of " +
                                std::to_string(def_.width) + "x" + std::to_string(def_.height));
  }
  if (stream_fd_ < 0) throw std::logic_error("FfmpegVideoSink::write after finish()");
  const std::uint8_t* data = frame.rgb.data();
  std::size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t sent = ::send(stream_fd_, data, left, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(stream_fd_);
      stream_fd_ = -1;
      failWithLog("it stopped reading frames (" + why + ")", waitForExit());
    }
    data += sent;
    left -= static_cast<std::size_t>(sent);
  }
  ++frames_;
}

void FfmpegVideoSink::finish() {
  if (finished_) return;
  if (stream_fd_ < 0) throw std::logic_error("FfmpegVideoSink::finish after a failure");
  ::close(stream_fd_);
  stream_fd_ = -1;
  const int status = waitForExit();
  if (frames_ == 0) failWithLog("no frames were written", status);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failWithLog("encoding failed", status);
  // the video's bytes reach the disk before its name does
  const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) failWithLog("it left no output file", status);
  ::fsync(fd);
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(temporary_, output_, ec);
  if (ec) {
    std::filesystem::remove(temporary_, ec);
    throw std::runtime_error("cannot move video into place '" + output_.string() +
                             "': " + ec.message());
  }
  finished_ = true;
}

}  // namespace pushsim::engine
