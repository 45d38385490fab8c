#pragma once
// Shared fixtures of the walking-plan tests: our humanoid's stand soles, pose comparison, and a
// walk in place with its phase state.
#include <gtest/gtest.h>

#include <array>

#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_timeline.hpp"
#include "control/walking/sole_pose.hpp"
#include "control/walking/walking_phase.hpp"

namespace pushsim::control::testing {

/// The soles of the humanoid's stand posture (docs/humanoid.md): (0, +-0.10), heading +x.
inline std::array<SolePose2, 2> standStart() {
  return {SolePose2{Eigen::Vector2d(0.0, 0.1), 0.0}, SolePose2{Eigen::Vector2d(0.0, -0.1), 0.0}};
}

inline void expectPoseNear(const SolePose2& actual, const SolePose2& expected, double tol) {
  EXPECT_NEAR(actual.p_W.x(), expected.p_W.x(), tol);
  EXPECT_NEAR(actual.p_W.y(), expected.p_W.y(), tol);
  EXPECT_NEAR(wrapAngle(actual.yaw - expected.yaw), 0.0, tol);
}

/// Four steps in place from soles at y = +-0.1, the left foot first: standing until 0.5 s, the
/// initial double support to 1.5 s, then step k swings over [1.5 + 1.1 k, 2.5 + 1.1 k] and the
/// final double support runs from 5.9 s to 6.9 s.
struct InPlaceWalk {
  FootstepPlan plan;
  GaitTimeline timeline;
  WalkingPhaseState phase;
  InPlaceWalk() {
    const SolePose2 start[2] = {{{0.0, 0.1}, 0.0}, {{0.0, -0.1}, 0.0}};
    GaitTiming timing;
    timing.single_support = 1.0;
    timing.double_support = 0.1;
    timing.t_start = 0.5;
    timing.initial_double_support = 1.0;
    timing.final_double_support = 1.0;
    plan = walkInPlace(start, 4, Side::Left, timing);
    timeline = makeGaitTimeline(plan);
    phase = initialWalkingPhase(plan);
  }
  /// The phase state while step k swings (the other foot carries), on the plan's clock.
  void swinging(int k) {
    const Side side = plan.steps[static_cast<size_t>(k)].side;
    phase.support = standingOn(otherSide(side));
    phase.swing_step = k;
    phase.next_step = k + 1;
    phase.t_touchdown_plan = 2.5 + 1.1 * k;
    phase.t_liftoff = 1.5 + 1.1 * k;
  }
  void standing(int next_step) {
    phase.support = SupportState::Double;
    phase.swing_step = -1;
    phase.next_step = next_step;
  }
};

}  // namespace pushsim::control::testing
