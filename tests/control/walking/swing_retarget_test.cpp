// A swing re-planned in flight: continuous with the reference it leaves, at rest on the new
// target at the end of the horizontal window, and the height untouched.
#include "control/walking/swing_retarget.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushsim::control {
namespace {

TEST(SwingRetarget, LeavesTheReferenceContinuouslyAndArrivesAtRest) {
  const SwingDef def = defaultSwingDef();
  const double T = 1.0;
  const SolePose2 from{{0.0, 0.1}, 0.0}, to{{0.05, 0.1}, 0.1}, moved{{0.08, 0.16}, -0.2};
  const SwingTiming timing = swingTiming(def, T);
  const double t0 = 0.5;  // inside the horizontal window
  const SwingReference now = swingReference(def, from, to, T, t0);
  const SwingRetarget r = retargetSwing(now, t0, moved, timing.t_horizontal_end);
  // at t0: the same position, velocity and acceleration
  SwingReference at = now;
  applySwingRetarget(r, t0, at);
  EXPECT_LT((at.p_W - now.p_W).norm(), 1e-12);
  EXPECT_LT((at.v_W - now.v_W).norm(), 1e-12);
  EXPECT_LT((at.a_W - now.a_W).norm(), 1e-9);
  EXPECT_NEAR(at.yaw, now.yaw, 1e-12);
  EXPECT_NEAR(at.yaw_rate, now.yaw_rate, 1e-12);
  // at the window's end and after it: on the moved target, at rest; the height is the swing's
  for (const double t : {timing.t_horizontal_end, 0.95, 1.2}) {
    SwingReference ref = swingReference(def, from, moved, T, t);
    const double z = ref.p_W.z(), vz = ref.v_W.z();
    applySwingRetarget(r, t, ref);
    EXPECT_LT((ref.p_W.head<2>() - moved.p_W).norm(), 1e-9) << t;
    EXPECT_LT(ref.v_W.head<2>().norm(), 1e-9) << t;
    EXPECT_LT(ref.a_W.head<2>().norm(), 1e-7) << t;
    EXPECT_NEAR(ref.yaw, moved.yaw, 1e-9) << t;
    EXPECT_EQ(ref.p_W.z(), z);
    EXPECT_EQ(ref.v_W.z(), vz);
  }
  // in between, the velocity is the derivative of the position (finite differences)
  const double h = 1e-6;
  for (const double t : {0.55, 0.65, 0.8}) {
    SwingReference a = now, b = now, c = now;
    applySwingRetarget(r, t - h, a);
    applySwingRetarget(r, t, b);
    applySwingRetarget(r, t + h, c);
    EXPECT_LT(((c.p_W - a.p_W) / (2 * h) - b.v_W).head<2>().norm(), 1e-6) << t;
    EXPECT_LT(((c.v_W - a.v_W) / (2 * h) - b.a_W).head<2>().norm(), 1e-4) << t;
  }
}

TEST(SwingRetarget, TurnsTheShortWayAndAnInactiveOneDoesNothing) {
  SwingReference now;
  now.yaw = 3.1;
  const SwingRetarget r = retargetSwing(now, 0.0, SolePose2{{0.0, 0.0}, -3.1}, 1.0);
  SwingReference end = now;
  applySwingRetarget(r, 1.0, end);
  EXPECT_NEAR(wrapAngle(end.yaw - (-3.1)), 0.0, 1e-12);
  EXPECT_NEAR(r.to.yaw, 3.1 + wrapAngle(-3.1 - 3.1), 1e-12);  // +0.083 rad, not -6.2
  SwingRetarget off;
  SwingReference same = now;
  applySwingRetarget(off, 0.5, same);
  EXPECT_EQ(same.yaw, now.yaw);
  EXPECT_EQ(same.p_W, now.p_W);
}

}  // namespace
}  // namespace pushsim::control
