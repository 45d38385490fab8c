#pragma once
// An MP4 (H.264, yuv420p, so common players open it) written by the ffmpeg program, fed raw
// RGB frames through a socket on its standard input. The video is encoded under a temporary
// name next to the output and renamed on finish(), so a killed run leaves no file that
// looks complete.
#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/render/frame_sink.hpp"

namespace pushsim::engine {

struct FfmpegVideoDef {
  int width = 1280;    ///< [px], even (yuv420p halves the chroma resolution)
  int height = 720;    ///< [px], even
  double fps = 30.0;   ///< frames per second of the video [1/s]
  int crf = 20;        ///< x264 constant rate factor in [0, 51]; lower is better quality
  std::string preset = "veryfast";  ///< x264 speed preset
  std::string program = "ffmpeg";   ///< executable, looked up in PATH
};

inline FfmpegVideoDef defaultFfmpegVideoDef() { return {}; }

class FfmpegVideoSink final : public FrameSink {
 public:
  /// Starts ffmpeg writing to a temporary file beside `output`.
  /// @throws std::invalid_argument for a bad def (odd size, fps <= 0, crf out of range),
  ///         std::runtime_error naming the program if it cannot be started (not installed).
  FfmpegVideoSink(std::filesystem::path output, const FfmpegVideoDef& def = defaultFfmpegVideoDef());
  /// Without finish(): stops ffmpeg and removes the temporary file.
  ~FfmpegVideoSink() override;
  FfmpegVideoSink(const FfmpegVideoSink&) = delete;
  FfmpegVideoSink& operator=(const FfmpegVideoSink&) = delete;

  /// @throws std::invalid_argument for a frame of another size, std::runtime_error with
  ///         ffmpeg's own message if it stopped.
  void write(const ImageRgb8& frame) override;
  /// Closes the stream, waits for ffmpeg and renames the video into place.
  /// @throws std::runtime_error with ffmpeg's message if it failed or wrote nothing.
  void finish() override;
  std::int64_t framesWritten() const override { return frames_; }

  const std::filesystem::path& output() const { return output_; }

 private:
  [[noreturn]] void failWithLog(const std::string& what, int wait_status);
  int waitForExit();
  std::string readLog();

  std::filesystem::path output_;
  std::filesystem::path temporary_;
  FfmpegVideoDef def_;
  pid_t pid_ = -1;
  int stream_fd_ = -1;          // our end of ffmpeg's stdin
  std::FILE* log_ = nullptr;    // ffmpeg's stderr, an anonymous temporary file
  std::int64_t frames_ = 0;
  bool finished_ = false;
};

}  // namespace pushsim::engine
