#pragma once
// Where rendered frames go: a PNG sequence or an MP4 through the ffmpeg program.
#include <cstdint>

#include "engine/render/image.hpp"

namespace pushsim::engine {

/// A consumer of equally sized RGB frames, in order.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// @throws std::invalid_argument if the frame's size differs from the first frame's (or the
  ///         sink's), std::runtime_error naming the output if it cannot be written.
  virtual void write(const ImageRgb8& frame) = 0;
  /// Completes the output. Until then no output file appears under its final name.
  /// @throws std::runtime_error naming the output on failure.
  virtual void finish() = 0;
  virtual std::int64_t framesWritten() const = 0;
};

}  // namespace pushsim::engine
