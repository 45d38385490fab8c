#include "engine/render/frame_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushsim::engine {
namespace {

TEST(FrameClock, FiveSecondsAtOneKilohertzGive150FramesAt30Fps) {
  const FrameClock clock(30.0, 1e-3);
  std::int64_t frames = 0;
  for (std::int64_t tick = 0; tick < 5000; ++tick) {
    const int due = clock.framesDueAt(tick);
    ASSERT_GE(due, 0);
    ASSERT_LE(due, 1);
    if (due == 1) {
      // frame k is taken at the first tick at or after k / 30 s: tick ceil(k * 1000 / 30)
      const auto expected = static_cast<std::int64_t>(std::ceil(frames * 1000.0 / 30.0 - 1e-9));
      EXPECT_EQ(tick, expected) << "frame " << frames;
      ++frames;
    }
  }
  EXPECT_EQ(frames, 150);
  EXPECT_EQ(clock.framesUpTo(4999), 150);
  EXPECT_EQ(clock.framesUpTo(-1), 0);
  EXPECT_EQ(clock.framesUpTo(0), 1);
}

TEST(FrameClock, TicksAlignedWithFramesAreNotSkippedByRounding) {
  // 0.1 s is not exact in binary; frame 3 must still come at tick 100, not 101
  const FrameClock clock(30.0, 1e-3);
  EXPECT_EQ(clock.framesDueAt(100), 1);
  EXPECT_EQ(clock.framesDueAt(101), 0);
  const FrameClock fifty(50.0, 0.001);
  for (std::int64_t k = 0; k < 1000; ++k) EXPECT_EQ(fifty.framesDueAt(20 * k), 1);
  EXPECT_EQ(fifty.framesUpTo(20 * 999 + 19), 1000);
}

TEST(FrameClock, FramesAreRepeatedWhenFpsExceedsThePhysicsRate) {
  const FrameClock clock(60.0, 1.0 / 20.0);
  std::int64_t total = 0;
  for (std::int64_t tick = 0; tick < 20; ++tick) {
    const int due = clock.framesDueAt(tick);
    EXPECT_EQ(due, tick == 0 ? 1 : 3);
    total += due;
  }
  // 0.95 s of simulation, frames 0..57
  EXPECT_EQ(total, 58);
}

TEST(FrameClock, OtherRatesAreDecoupledFromPhysics) {
  const FrameClock clock(24.0, 1.0 / 240.0);
  std::int64_t total = 0;
  for (std::int64_t tick = 0; tick < 2400; ++tick) total += clock.framesDueAt(tick);
  EXPECT_EQ(total, 240);
  EXPECT_DOUBLE_EQ(clock.frameTime(48), 2.0);
}

TEST(FrameClock, RejectsBadRates) {
  EXPECT_THROW(FrameClock(0.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(FrameClock(-30.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(FrameClock(30.0, 0.0), std::invalid_argument);
  EXPECT_THROW(FrameClock(std::nan(""), 1e-3), std::invalid_argument);
  EXPECT_THROW(FrameClock(30.0, 1e-3).framesDueAt(-1), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
