#pragma once
// Frames as DIR/frame_000000.png, frame_000001.png, ..., each written atomically.
#include <filesystem>

#include "engine/render/frame_sink.hpp"

namespace pushsim::engine {

class PngSequenceSink final : public FrameSink {
 public:
  /// Creates `directory` (and its parents) if needed.
  /// @throws std::runtime_error naming the directory if it cannot be created.
  explicit PngSequenceSink(std::filesystem::path directory);

  void write(const ImageRgb8& frame) override;
  /// Every frame is complete as soon as write() returns; nothing is left to do.
  void finish() override {}
  std::int64_t framesWritten() const override { return frames_; }

  /// Path of frame k: DIR/frame_%06d.png.
  std::filesystem::path framePath(std::int64_t k) const;

 private:
  std::filesystem::path directory_;
  std::int64_t frames_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace pushsim::engine
