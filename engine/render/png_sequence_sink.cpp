#include "engine/render/png_sequence_sink.hpp"

#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace pushsim::engine {

PngSequenceSink::PngSequenceSink(std::filesystem::path directory)
    : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw std::runtime_error("cannot create frame directory '" + directory_.string() +
                             "': " + (ec ? ec.message() : "not a directory"));
  }
}

std::filesystem::path PngSequenceSink::framePath(std::int64_t k) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(k));
  return directory_ / name;
}

void PngSequenceSink::write(const ImageRgb8& frame) {
  if (frames_ == 0) {
    width_ = frame.width;
    height_ = frame.height;
  } else if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("PngSequenceSink: frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " px after frames of " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  writePng(framePath(frames_), frame);
  ++frames_;
}

}  // namespace pushsim::engine
