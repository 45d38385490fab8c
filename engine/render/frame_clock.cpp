#include "engine/render/frame_clock.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::engine {

FrameClock::FrameClock(double fps, double dt) : fps_(fps), dt_(dt) {
  if (!std::isfinite(fps) || fps <= 0.0) {
    throw std::invalid_argument("FrameClock: fps must be finite and > 0, got " +
                                std::to_string(fps));
  }
  if (!std::isfinite(dt) || dt <= 0.0) {
    throw std::invalid_argument("FrameClock: dt must be finite and > 0, got " + std::to_string(dt));
  }
}

std::int64_t FrameClock::framesUpTo(std::int64_t tick) const {
  if (tick < 0) return 0;
  // frames k with k / fps <= tick * dt, counted from frame 0 at t = 0
  return static_cast<std::int64_t>(std::floor(static_cast<double>(tick) * dt_ * fps_ + 1e-9)) + 1;
}

int FrameClock::framesDueAt(std::int64_t tick) const {
  if (tick < 0) throw std::invalid_argument("FrameClock::framesDueAt: negative tick");
  return static_cast<int>(framesUpTo(tick) - framesUpTo(tick - 1));
}

}  // namespace pushsim::engine
