#include "engine/world/push.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pushsim::engine {
namespace {

// the impulse delivered when the push is resampled at period dt from t = 0 to t_end
Eigen::Vector3d resampledImpulse(const PushDef& push, double dt, double t_end) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const long n = std::lround(t_end / dt);
  for (long k = 0; k < n; ++k) sum += meanPushForce(push, k * dt, (k + 1) * dt) * dt;
  return sum;
}

PushDef constantPush(double force, double duration, double start) {
  PushDef p;
  p.name = "c";
  p.link = "chest";
  p.direction_W = Eigen::Vector3d(0, 1, 0);
  p.force = force;
  p.duration = duration;
  p.start = start;
  return p;
}

TEST(Push, Constant150NFor100msDelivers15Ns) {
  const PushDef p = constantPush(150.0, 0.1, 1.0);
  validatePushDef(p);
  const Eigen::Vector3d j = resampledImpulse(p, 1e-3, 2.0);
  EXPECT_NEAR(j.y(), 15.0, 1e-9);
  EXPECT_NEAR(j.x(), 0.0, 1e-15);
  EXPECT_NEAR(totalImpulse(p).y(), 15.0, 1e-12);
}

TEST(Push, StartBetweenTicksStillDeliversTheExactImpulse) {
  const PushDef p = constantPush(150.0, 0.1, 1.00037);
  EXPECT_NEAR(resampledImpulse(p, 1e-3, 2.0).y(), 15.0, 1e-9);
  // the first tick carries only the part of the push inside it
  EXPECT_NEAR(meanPushForce(p, 1.000, 1.001).y(), 150.0 * 0.63, 1e-8);
}

TEST(Push, HalfSineImpulseIsTwoPeakDurationOverPi) {
  PushDef p = constantPush(300.0, 0.08, 0.5);
  p.profile = PushProfileType::HalfSine;
  const double expected = 2.0 * 300.0 * 0.08 / std::numbers::pi;
  EXPECT_NEAR(resampledImpulse(p, 1e-3, 1.0).y(), expected, 1e-9);
  EXPECT_NEAR(resampledImpulse(p, 7e-4, 1.0).y(), expected, 1e-9);
  // the mean over a tiny interval at the middle is the peak
  EXPECT_NEAR(meanPushForce(p, 0.54 - 1e-7, 0.54 + 1e-7).y(), 300.0, 1e-6);
}

TEST(Push, RecordedProfileIsResampledPiecewiseLinearly) {
  PushDef p;
  p.name = "r";
  p.link = "chest";
  p.profile = PushProfileType::Recorded;
  p.start = 0.2;
  // a triangle: 0 -> 100 N along x in 0.01 s, back to 0 at 0.03 s; samples off the 1 ms grid
  p.recorded.t = {0.0, 0.01, 0.03};
  p.recorded.f_W = {Eigen::Vector3d::Zero(), Eigen::Vector3d(100, 0, 0), Eigen::Vector3d::Zero()};
  validatePushDef(p);
  EXPECT_NEAR(totalImpulse(p).x(), 0.5 * 0.03 * 100.0, 1e-12);
  EXPECT_NEAR(resampledImpulse(p, 1e-3, 1.0).x(), 1.5, 1e-12);
  EXPECT_NEAR(resampledImpulse(p, 3e-4, 1.0).x(), 1.5, 1e-12);
  // tick [0.205, 0.206] s lies on the rising edge: mean = force at its midpoint
  EXPECT_NEAR(meanPushForce(p, 0.205, 0.206).x(), 55.0, 1e-9);
  // tick straddling the peak: (1/dt) * integral of the two linear pieces
  const double rising = 0.5 * (95.0 + 100.0) * 0.0005;
  const double falling = 0.5 * (100.0 + 97.5) * 0.0005;
  EXPECT_NEAR(meanPushForce(p, 0.2095, 0.2105).x(), (rising + falling) / 0.001, 1e-9);
  EXPECT_TRUE(meanPushForce(p, 0.25, 0.26).isZero(0.0));
  p.scale = 2.0;
  EXPECT_NEAR(totalImpulse(p).x(), 3.0, 1e-12);
}

TEST(Push, RecordedApplicationPointIsInterpolated) {
  PushDef p;
  p.name = "r";
  p.link = "chest";
  p.profile = PushProfileType::Recorded;
  p.recorded.t = {0.0, 0.1};
  p.recorded.f_W = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0)};
  p.recorded.p_L = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0.2)};
  EXPECT_NEAR(pushPoint(p, 0.05).z(), 0.1, 1e-15);
  EXPECT_NEAR(pushPoint(p, 1.0).z(), 0.2, 1e-15);
}

TEST(Push, InvalidDefinitionsAreRejectedWithTheirName) {
  PushDef p = constantPush(-1.0, 0.1, 0.0);
  p.name = "bad";
  try {
    validatePushDef(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("push 'bad'"), std::string::npos);
  }
  p = constantPush(10.0, 0.0, 0.0);
  EXPECT_THROW(validatePushDef(p), std::invalid_argument);
  p = constantPush(10.0, 0.1, 0.0);
  p.direction_W = Eigen::Vector3d(0, 2, 0);
  EXPECT_THROW(validatePushDef(p), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
