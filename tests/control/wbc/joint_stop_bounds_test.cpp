#include "control/wbc/joint_stop_bounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pushsim::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// one step of the discrete motion the bound assumes (exact for a constant qdd over dt)
void step(double& q, double& v, double qdd, double dt) {
  q += dt * v + 0.5 * dt * dt * qdd;
  v += dt * qdd;
}

TEST(JointStopBounds, FarFromTheStopsAtRestNothingBinds) {
  const JointAccelerationBounds b = jointStopBounds(0.0, 0.0, -1.0, 1.0, 50.0, 1e-3);
  // a joint 1 rad from a stop may accelerate at well over the braking: sqrt(8 a D) / (2 dt)
  EXPECT_NEAR(b.upper, (std::sqrt(50.0 * 50.0 * 1e-6 + 8.0 * 50.0 * 1.0) - 50.0 * 1e-3) / 2e-3, 1e-9);
  EXPECT_NEAR(b.lower, -b.upper, 1e-9);
  EXPECT_GT(b.upper, 5e3);
}

TEST(JointStopBounds, AtAStopAtRestItMayOnlyMoveAway) {
  const JointAccelerationBounds up = jointStopBounds(1.0, 0.0, -1.0, 1.0, 50.0, 1e-3);
  EXPECT_NEAR(up.upper, 0.0, 1e-12);
  EXPECT_LT(up.lower, -5e3);
  const JointAccelerationBounds down = jointStopBounds(-1.0, 0.0, -1.0, 1.0, 50.0, 1e-3);
  EXPECT_NEAR(down.lower, 0.0, 1e-12);
  EXPECT_GT(down.upper, 5e3);
}

// on the braking parabola v^2 = 2 a (q_max - q) the only viable command is to brake at a
TEST(JointStopBounds, OnTheBrakingCurveItBrakesAtTheAssumedRate) {
  const double a = 40.0, dt = 1e-3;
  for (const double v : {0.5, 2.0, 6.0}) {
    const double q = 1.0 - v * v / (2.0 * a);
    const JointAccelerationBounds b = jointStopBounds(q, v, -1.0, 1.0, a, dt);
    EXPECT_NEAR(b.upper, -a, 1e-6) << "v " << v;
  }
}

// past the stop, or too fast to stop before it, the bound asks for -a_brake and no more
TEST(JointStopBounds, ANonViableStateIsBoundedByTheBrakingItself) {
  const double a = 40.0;
  EXPECT_DOUBLE_EQ(jointStopBounds(1.02, 0.0, -1.0, 1.0, a, 1e-3).upper, -a);
  EXPECT_DOUBLE_EQ(jointStopBounds(0.9, 5.0, -1.0, 1.0, a, 1e-3).upper, -a);  // 5^2 / 80 > 0.1
  EXPECT_DOUBLE_EQ(jointStopBounds(-1.05, -1.0, -1.0, 1.0, a, 1e-3).lower, a);
}

// the closed loop the bound is for: a joint that always accelerates as hard as the bound lets
// it, from rest or thrown at the stop, never passes the stop and never brakes harder than a
TEST(JointStopBounds, AlwaysTakingTheBoundNeverPassesTheStop) {
  const double a = 30.0, dt = 1e-3, q_max = 0.8;
  for (const double v0 : {0.0, 1.0, 4.0, 6.9}) {  // 6.9^2 / 60 < 0.8 + 0.0: viable at q = 0
    double q = 0.0, v = v0, q_peak = q;
    for (int k = 0; k < 3000; ++k) {
      const JointAccelerationBounds b = jointStopBounds(q, v, -kInf, q_max, a, dt);
      ASSERT_GE(b.upper, -a - 1e-9) << "v0 " << v0 << " step " << k;
      step(q, v, b.upper, dt);
      q_peak = std::max(q_peak, q);
    }
    EXPECT_LE(q_peak, q_max + 1e-12) << "v0 " << v0;
    EXPECT_NEAR(q, q_max, 1e-3) << "v0 " << v0;  // and it comes to rest at the stop
    EXPECT_NEAR(v, 0.0, 0.05) << "v0 " << v0;
  }
}

TEST(JointStopBounds, AnInfiniteStopIsNoBound) {
  const JointAccelerationBounds b = jointStopBounds(3.0, 10.0, -kInf, kInf, 30.0, 1e-3);
  EXPECT_EQ(b.lower, -kInf);
  EXPECT_EQ(b.upper, kInf);
}

// a range narrower than one step's braking: the two bounds meet in the middle, never cross
TEST(JointStopBounds, TheBoundsNeverCross) {
  for (const double q : {-0.002, 0.0, 0.001, 0.003}) {
    for (const double v : {-3.0, 0.0, 2.0}) {
      const JointAccelerationBounds b = jointStopBounds(q, v, -0.001, 0.001, 30.0, 1e-3);
      EXPECT_LE(b.lower, b.upper) << q << " " << v;
      EXPECT_LE(b.lower, 30.0);
      EXPECT_GE(b.upper, -30.0);
    }
  }
}

}  // namespace
}  // namespace pushsim::control
