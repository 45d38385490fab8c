#pragma once
// Which physics ticks produce video frames: a pure function of the tick index, so frames
// are decoupled from the physics rate and a replayed run emits exactly the same frames.
#include <cstdint>

namespace pushsim::engine {

/// Frame k of a video at `fps` shows the simulation at time k / fps. With physics tick i at
/// time i * dt, frame k is taken at the first tick with i * dt >= k / fps (within 1e-9 of a
/// frame, so rounding in i * dt never skips or doubles a frame).
class FrameClock {
 public:
  /// @param fps  frames per second of the video [1/s], > 0
  /// @param dt   physics tick period [s], > 0
  /// @throws std::invalid_argument for non-positive or non-finite values.
  FrameClock(double fps, double dt);

  /// Frames due at tick `tick`: usually 0 or 1; more when fps exceeds the physics rate, and
  /// then the same state is written several times so the video keeps its duration.
  /// @pre tick >= 0
  int framesDueAt(std::int64_t tick) const;

  /// Frames due at ticks 0..tick, i.e. the frames covering simulated time [0, tick * dt].
  std::int64_t framesUpTo(std::int64_t tick) const;

  /// Simulated time frame k shows [s].
  double frameTime(std::int64_t k) const { return static_cast<double>(k) / fps_; }

  double fps() const { return fps_; }
  double dt() const { return dt_; }

 private:
  double fps_;
  double dt_;
};

}  // namespace pushsim::engine
