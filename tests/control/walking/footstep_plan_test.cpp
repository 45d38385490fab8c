#include "control/walking/footstep_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::expectPoseNear;
using testing::standStart;

constexpr double kTol = 1e-12;

TEST(FootstepPlan, StartFrameIsTheMidpointWithTheMeanHeading) {
  SolePose2 start[2] = {{{1.0, 2.2}, 0.1}, {{1.2, 2.0}, 0.3}};
  const SolePose2 M = startFrame(start);
  EXPECT_NEAR(M.p_W.x(), 1.1, kTol);
  EXPECT_NEAR(M.p_W.y(), 2.1, kTol);
  EXPECT_NEAR(M.yaw, 0.2, kTol);
  // the mean of two headings either side of pi is pi, not 0
  SolePose2 across[2] = {{{0.0, 0.1}, M_PI - 0.1}, {{0.0, -0.1}, -M_PI + 0.1}};
  EXPECT_NEAR(std::abs(startFrame(across).yaw), M_PI, 1e-12);
}

TEST(FootstepPlan, StanceWidthIsMeasuredAcrossTheStartFrame) {
  const auto start = standStart();
  EXPECT_NEAR(stanceWidth(start.data()), 0.2, kTol);
  // one foot ahead: the width is still the lateral distance, not the diagonal
  SolePose2 staggered[2] = {{{0.1, 0.1}, 0.0}, {{-0.1, -0.1}, 0.0}};
  EXPECT_NEAR(stanceWidth(staggered), 0.2, kTol);
}

TEST(FootstepPlan, InPlaceStepsLandWhereTheFeetAre) {
  const auto start = standStart();
  const FootstepPlan plan = walkInPlace(start.data(), 5, Side::Left, GaitTiming{});
  ASSERT_EQ(plan.steps.size(), 5u);
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Footstep& s = plan.steps[k];
    EXPECT_EQ(s.side, k % 2 == 0 ? Side::Left : Side::Right) << k;
    expectPoseNear(s.target, start[index(s.side)], 0.0);
    EXPECT_DOUBLE_EQ(s.single_support, 1.0);
    EXPECT_DOUBLE_EQ(s.double_support, 0.1);
  }
  EXPECT_EQ(walkInPlace(start.data(), 2, Side::Right, GaitTiming{}).steps[0].side, Side::Right);
  EXPECT_THROW(walkInPlace(start.data(), 0, Side::Left, GaitTiming{}), std::invalid_argument);
}

TEST(FootstepPlan, ForwardFootprintsAdvanceOneStepLengthEachAndCloseSquared) {
  const auto start = standStart();
  const FootstepPlan plan = walkStraight(start.data(), 5, 0.25, 0.2, Side::Left, GaitTiming{});
  ASSERT_EQ(plan.steps.size(), 5u);
  const double x[] = {0.25, 0.5, 0.75, 1.0, 1.0};
  for (std::size_t k = 0; k < 5; ++k) {
    const Footstep& s = plan.steps[k];
    EXPECT_EQ(s.side, k % 2 == 0 ? Side::Left : Side::Right) << k;
    expectPoseNear(s.target, {{x[k], s.side == Side::Left ? 0.1 : -0.1}, 0.0}, kTol);
  }
  SolePose2 end[2];
  finalSoles(plan, end);
  EXPECT_NEAR(end[0].p_W.x(), end[1].p_W.x(), kTol);
  EXPECT_NEAR(end[0].p_W.y() - end[1].p_W.y(), 0.2, kTol);
}

TEST(FootstepPlan, BackwardWalkingMirrorsForwardInX) {
  const auto start = standStart();
  const FootstepPlan fwd = walkStraight(start.data(), 4, 0.2, 0.2, Side::Left, GaitTiming{});
  const FootstepPlan bwd = walkStraight(start.data(), 4, -0.2, 0.2, Side::Left, GaitTiming{});
  ASSERT_EQ(bwd.steps.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(bwd.steps[k].target.p_W.x(), -fwd.steps[k].target.p_W.x(), kTol);
    EXPECT_NEAR(bwd.steps[k].target.p_W.y(), fwd.steps[k].target.p_W.y(), kTol);
  }
  EXPECT_NEAR(bwd.steps.back().target.p_W.x(), -0.6, kTol);  // three advances, then the close
}

// a walk from a moved and turned start is the walk from the origin, moved and turned alike
TEST(FootstepPlan, GeneratedWalksFollowTheStartFrame) {
  const auto origin = standStart();
  const SolePose2 X{{1.5, -0.7}, 0.9};
  SolePose2 moved[2];
  for (int i = 0; i < 2; ++i) moved[i] = {X.toWorld(origin[i].p_W), X.yaw + origin[i].yaw};
  const GaitTiming timing;
  const FootstepPlan plans[][2] = {
      {walkStraight(origin.data(), 5, 0.2, 0.22, Side::Left, timing),
       walkStraight(moved, 5, 0.2, 0.22, Side::Left, timing)},
      {walkSideways(origin.data(), 4, 0.1, 0.2, Side::Right, Side::Right, timing),
       walkSideways(moved, 4, 0.1, 0.2, Side::Right, Side::Right, timing)},
      {walkTurning(origin.data(), 6, 0.25, 0.4, 0.2, Side::Left, timing),
       walkTurning(moved, 6, 0.25, 0.4, 0.2, Side::Left, timing)}};
  for (const auto& pair : plans) {
    ASSERT_EQ(pair[0].steps.size(), pair[1].steps.size());
    for (std::size_t k = 0; k < pair[0].steps.size(); ++k) {
      const SolePose2& a = pair[0].steps[k].target;
      expectPoseNear(pair[1].steps[k].target, {X.toWorld(a.p_W), wrapAngle(X.yaw + a.yaw)}, 1e-12);
    }
  }
}

TEST(FootstepPlan, SidewaysTheLeadingFootStepsOutAndTheOtherFollowsToTheWidth) {
  const auto start = standStart();
  const FootstepPlan left = walkSideways(start.data(), 4, 0.1, 0.2, Side::Left, Side::Left, {});
  ASSERT_EQ(left.steps.size(), 4u);
  const Side sides[] = {Side::Left, Side::Right, Side::Left, Side::Right};
  const double y[] = {0.2, 0.0, 0.3, 0.1};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(left.steps[k].side, sides[k]) << k;
    expectPoseNear(left.steps[k].target, {{0.0, y[k]}, 0.0}, kTol);
  }
  // the stance opens to width + step_length, then closes to width
  EXPECT_NEAR(left.steps[0].target.p_W.y() - start[1].p_W.y(), 0.3, kTol);
  EXPECT_NEAR(left.steps[1].target.p_W.y() - left.steps[0].target.p_W.y(), -0.2, kTol);

  const FootstepPlan right = walkSideways(start.data(), 2, 0.15, 0.2, Side::Right, Side::Right, {});
  EXPECT_EQ(right.steps[0].side, Side::Right);
  EXPECT_NEAR(right.steps[0].target.p_W.y(), -0.25, kTol);
  EXPECT_NEAR(right.steps[1].target.p_W.y(), -0.05, kTol);
  EXPECT_THROW(walkSideways(start.data(), 3, 0.1, 0.2, Side::Left, Side::Left, {}),
               std::invalid_argument);
  EXPECT_THROW(walkSideways(start.data(), 2, 0.0, 0.2, Side::Left, Side::Left, {}),
               std::invalid_argument);
}

TEST(FootstepPlan, TurningOnTheSpotTurnsByHalfTheStepsTimesTurnAtConstantWidth) {
  const auto start = standStart();
  const double turn = 0.2;
  const FootstepPlan plan = walkTurning(start.data(), 6, turn, 0.0, 0.2, Side::Left, {});
  ASSERT_EQ(plan.steps.size(), 6u);
  SolePose2 sole[2] = {start[0], start[1]};
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Footstep& s = plan.steps[k];
    EXPECT_EQ(s.side, k % 2 == 0 ? Side::Left : Side::Right) << k;
    // every step turns its own foot by turn
    EXPECT_NEAR(wrapAngle(s.target.yaw - sole[index(s.side)].yaw), turn, kTol) << k;
    sole[index(s.side)] = s.target;
    if (k % 2 == 1) {
      // squared-up after each pair: same heading, width across it, centred on the origin
      const double heading = (k + 1) / 2 * turn;
      EXPECT_NEAR(sole[0].yaw, heading, kTol);
      EXPECT_NEAR(sole[1].yaw, heading, kTol);
      EXPECT_NEAR((sole[0].p_W - sole[1].p_W).norm(), 0.2, kTol);
      EXPECT_NEAR(sole[1].toSole(sole[0].p_W).x(), 0.0, kTol);
      EXPECT_NEAR((0.5 * (sole[0].p_W + sole[1].p_W)).norm(), 0.0, kTol);
    }
  }
  EXPECT_NEAR(sole[0].yaw, 3 * turn, kTol);

  const FootstepPlan right = walkTurning(start.data(), 4, -0.3, 0.0, 0.2, Side::Right, {});
  SolePose2 end[2];
  finalSoles(right, end);
  EXPECT_EQ(right.steps[0].side, Side::Right);
  EXPECT_NEAR(end[0].yaw, -0.6, kTol);
  EXPECT_NEAR(end[1].yaw, -0.6, kTol);
  EXPECT_THROW(walkTurning(start.data(), 5, 0.2, 0.0, 0.2, Side::Left, {}), std::invalid_argument);
  EXPECT_THROW(walkTurning(start.data(), 4, 0.2, -0.1, 0.2, Side::Left, {}), std::invalid_argument);
}

TEST(FootstepPlan, TurningAboutACentreKeepsTheStanceOnACircle) {
  const auto start = standStart();
  const double radius = 0.5;
  const FootstepPlan plan = walkTurning(start.data(), 8, 0.15, radius, 0.2, Side::Left, {});
  const Eigen::Vector2d c_W(0.0, radius);  // a left turn's centre is on the left
  for (std::size_t k = 1; k < plan.steps.size(); k += 2) {
    const SolePose2& l = plan.steps[k - 1].target;
    const SolePose2& r = plan.steps[k].target;
    const Eigen::Vector2d mid = 0.5 * (l.p_W + r.p_W);
    EXPECT_NEAR((mid - c_W).norm(), radius, kTol) << k;
    EXPECT_NEAR((l.p_W - c_W).norm(), radius - 0.1, kTol) << k;
    EXPECT_NEAR((r.p_W - c_W).norm(), radius + 0.1, kTol) << k;
    EXPECT_NEAR((l.p_W - r.p_W).norm(), 0.2, kTol) << k;
    // the heading is tangent to the circle
    EXPECT_NEAR(std::atan2(mid.y() - c_W.y(), mid.x() - c_W.x()) + M_PI / 2.0, l.yaw, kTol);
  }
}

TEST(FootstepPlan, ExplicitPlanKeepsItsStepsAndTheEndTimeAddsEveryPhase) {
  const auto start = standStart();
  GaitTiming timing;
  timing.t_start = 0.5;
  timing.initial_double_support = 0.8;
  timing.final_double_support = 0.6;
  const FootstepPlan plan = explicitFootstepPlan(
      start.data(), {{Side::Right, {{0.1, -0.1}, 0.0}, 0.7, 0.2}, {Side::Left, {{0.2, 0.1}, 0.1}, 0.9, 0.0}},
      timing);
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.steps[0].single_support, 0.7);
  EXPECT_NEAR(planEndTime(plan), 0.5 + 0.8 + 0.7 + 0.2 + 0.9 + 0.0 + 0.6, kTol);
  SolePose2 end[2];
  finalSoles(plan, end);
  expectPoseNear(end[0], {{0.2, 0.1}, 0.1}, 0.0);
  expectPoseNear(end[1], {{0.1, -0.1}, 0.0}, 0.0);
  EXPECT_THROW(explicitFootstepPlan(start.data(), {}, timing), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
