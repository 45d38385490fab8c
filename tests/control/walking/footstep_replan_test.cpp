// Replanning a walk in progress: the started steps stay to the bit, the new gait's steps
// follow from where they leave the feet, and the cases where the walk starts afresh.
#include "control/walking/footstep_replan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/walking/gait_timeline.hpp"
#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::expectPoseNear;
using testing::standStart;

// walk_in_place.yaml's walk: 10 steps in place from the left, 1.0 s single and 0.1 s double
// support, the shift starting at 0.5 s: step k swings over [1.5 + 1.1 k, 2.5 + 1.1 k)
FootstepPlan inPlaceWalk(int steps = 10) {
  GaitTiming timing;
  timing.t_start = 0.5;
  const auto start = standStart();
  return walkInPlace(start.data(), steps, Side::Left, timing);
}

double swingStart(int k) { return 1.5 + 1.1 * k; }

GaitDef inPlaceDef(int steps, double single_support) {
  GaitDef d = defaultGaitDef();
  d.pattern = GaitPattern::InPlace;
  d.steps = steps;
  d.single_support = single_support;
  return d;
}

void expectSameStep(const Footstep& a, const Footstep& b, int k) {
  EXPECT_EQ(a.side, b.side) << "step " << k;
  EXPECT_EQ(a.target.p_W, b.target.p_W) << "step " << k;
  EXPECT_EQ(a.target.yaw, b.target.yaw) << "step " << k;
  EXPECT_EQ(a.single_support, b.single_support) << "step " << k;
  EXPECT_EQ(a.double_support, b.double_support) << "step " << k;
}

TEST(FootstepReplan, AContinuedWalkKeepsTheStartedStepsAndItsTiming) {
  const FootstepPlan old = inPlaceWalk();
  // step 2 (left) half-way through its swing: steps 0, 1, 2 have lifted off
  const double t = swingStart(2) + 0.5;
  const FootstepPlan plan = replanFootsteps(old, 3, inPlaceDef(4, 0.8), t);
  ASSERT_EQ(plan.steps.size(), 3u + 4u);
  for (int k = 0; k < 3; ++k) expectSameStep(plan.steps[k], old.steps[k], k);
  EXPECT_EQ(plan.t_start, old.t_start);
  EXPECT_EQ(plan.initial_double_support, old.initial_double_support);
  EXPECT_EQ(plan.start[0].p_W, old.start[0].p_W);
  // the new steps alternate on from the last kept one (left), in place, at the new timing
  for (int k = 3; k < 7; ++k) {
    const Side side = k % 2 == 1 ? Side::Right : Side::Left;
    EXPECT_EQ(plan.steps[k].side, side) << k;
    expectPoseNear(plan.steps[k].target, old.start[index(side)], 1e-15);
    EXPECT_EQ(plan.steps[k].single_support, 0.8);
    EXPECT_EQ(plan.steps[k].double_support, 0.1);
  }
  // the walk's timeline up to the next lift-off is the old one: the swing now, and step 3
  // lifting off when it would have
  const GaitTimeline a = makeGaitTimeline(old);
  const GaitTimeline b = makeGaitTimeline(plan);
  const GaitPhase& pa = a.phases[phaseIndexAt(a, t)];
  const GaitPhase& pb = b.phases[phaseIndexAt(b, t)];
  EXPECT_EQ(pa.type, pb.type);
  EXPECT_EQ(pa.step, pb.step);
  EXPECT_EQ(pa.t_begin, pb.t_begin);
  EXPECT_EQ(pa.t_end, pb.t_end);
  EXPECT_NEAR(b.phases[phaseIndexAt(b, swingStart(3) + 1e-9)].t_begin, swingStart(3), 1e-12);
  EXPECT_EQ(b.phases[phaseIndexAt(b, swingStart(3) + 1e-9)].step, 3);
  EXPECT_NEAR(b.phases[phaseIndexAt(b, swingStart(3) + 1e-9)].duration(), 0.8, 1e-12);
}

TEST(FootstepReplan, ANewPatternStartsFromTheLastKeptFootprints) {
  const FootstepPlan old = inPlaceWalk();
  GaitDef forward = defaultGaitDef();
  forward.pattern = GaitPattern::Forward;
  forward.steps = 3;
  forward.step_length = 0.1;
  // in the double support after step 1 (right): two steps kept, the left foot steps next
  const double t = swingStart(1) + 1.05;
  const FootstepPlan plan = replanFootsteps(old, 2, forward, t);
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_EQ(plan.steps[2].side, Side::Left);
  EXPECT_EQ(plan.steps[3].side, Side::Right);
  EXPECT_EQ(plan.steps[4].side, Side::Left);
  expectPoseNear(plan.steps[2].target, {Eigen::Vector2d(0.1, 0.1), 0.0}, 1e-12);
  expectPoseNear(plan.steps[3].target, {Eigen::Vector2d(0.2, -0.1), 0.0}, 1e-12);
  expectPoseNear(plan.steps[4].target, {Eigen::Vector2d(0.2, 0.1), 0.0}, 1e-12);  // closes
  // sideways leads with its own foot, whichever stepped last
  GaitDef sideways = forward;
  sideways.pattern = GaitPattern::SidewaysRight;
  sideways.steps = 2;
  const FootstepPlan side = replanFootsteps(old, 2, sideways, t);
  EXPECT_EQ(side.steps[2].side, Side::Right);
  expectPoseNear(side.steps[2].target, {Eigen::Vector2d(0.0, -0.2), 0.0}, 1e-12);
}

TEST(FootstepReplan, StandingBeforeOrAfterTheWalkStartsAFreshOne) {
  const FootstepPlan old = inPlaceWalk(2);
  const GaitDef def = inPlaceDef(4, 0.9);
  // before the shift: from the start soles, shortly after now
  const FootstepPlan before = replanFootsteps(old, 0, def, 0.2);
  EXPECT_NEAR(before.t_start, 0.2 + kReplanLead, 1e-15);
  ASSERT_EQ(before.steps.size(), 4u);
  EXPECT_EQ(before.steps[0].side, Side::Left);
  EXPECT_EQ(before.initial_double_support, def.initial_double_support);
  // after the last step's double support (in the final recentring): from where the feet are
  const double t_end_steps = swingStart(2);  // the final double support begins
  FootstepPlan moved = old;
  moved.steps[1].target.p_W.x() = 0.05;
  const FootstepPlan after = replanFootsteps(moved, 2, def, t_end_steps + 0.3);
  EXPECT_NEAR(after.t_start, t_end_steps + 0.3 + kReplanLead, 1e-12);
  EXPECT_EQ(after.start[1].p_W.x(), 0.05);
  EXPECT_EQ(after.steps[1].target.p_W.x(), 0.05);  // in place where it now stands
  EXPECT_FALSE(walkingAt(old, 2, t_end_steps + 0.3));
  EXPECT_TRUE(walkingAt(old, 2, t_end_steps - 0.05));
  // a plan without steps (a stopped walk) too
  FootstepPlan none = old;
  none.steps.clear();
  EXPECT_EQ(replanFootsteps(none, 0, def, 7.0).t_start, 7.0 + kReplanLead);
}

TEST(FootstepReplan, TheFirstShiftCarriesOnOnlyTowardsTheSameFoot) {
  const FootstepPlan old = inPlaceWalk();
  const double t = 1.0;  // the shift onto the right foot is under way (0.5 .. 1.5 s)
  const FootstepPlan same = replanFootsteps(old, 0, inPlaceDef(3, 0.7), t);
  EXPECT_EQ(same.t_start, old.t_start);
  EXPECT_EQ(same.steps.size(), 3u);
  EXPECT_EQ(same.steps[0].single_support, 0.7);
  GaitDef right = inPlaceDef(3, 0.7);
  right.first_foot = FirstFoot::Right;
  const FootstepPlan other = replanFootsteps(old, 0, right, t);
  EXPECT_NEAR(other.t_start, t + kReplanLead, 1e-15);
  EXPECT_EQ(other.steps[0].side, Side::Right);
}

TEST(FootstepReplan, BadRequestsAreErrors) {
  const FootstepPlan old = inPlaceWalk(4);
  const GaitDef def = inPlaceDef(2, 1.0);
  EXPECT_THROW(replanFootsteps(old, -1, def, 2.0), std::invalid_argument);
  EXPECT_THROW(replanFootsteps(old, 5, def, 2.0), std::invalid_argument);
  EXPECT_THROW(replanFootsteps(old, 1, def, std::nan("")), std::invalid_argument);
  GaitDef bad = def;
  bad.single_support = -1.0;
  try {
    replanFootsteps(old, 1, bad, 2.0);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("single_support"), std::string::npos) << e.what();
  }
  // a walk that steps cannot go on shifting its weight only (or the other way round)
  GaitDef shift = def;
  shift.lift = false;
  try {
    replanFootsteps(old, 1, shift, 2.0);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lift: the walk in progress steps"), std::string::npos) << e.what();
  }
  // but a fresh walk may, once the robot stands
  EXPECT_FALSE(replanFootsteps(old, 0, shift, 0.2).lift_feet);
  // one step counted while the second should have lifted off at 2.6 s already
  try {
    replanFootsteps(old, 1, def, 3.0);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("step 1 (right) should have lifted off at 2.6 s"), std::string::npos)
        << e.what();
  }
}

// the ZMP preview has planned on the steps in its window: those lifting off within the
// horizon stay, and the new gait starts after them
TEST(FootstepReplan, StepsInsideTheCommitHorizonStay) {
  const FootstepPlan old = inPlaceWalk();
  const double t = 2.0;  // step 0 swings; step 1 lifts off at 2.6 s, step 2 at 3.7 s
  const FootstepPlan a = replanFootsteps(old, 1, inPlaceDef(4, 0.7), t, 1.6);
  ASSERT_EQ(a.steps.size(), 2u + 4u);
  for (int k = 0; k < 2; ++k) expectSameStep(a.steps[k], old.steps[k], k);
  EXPECT_EQ(a.steps[2].side, Side::Left);
  EXPECT_EQ(a.steps[2].single_support, 0.7);
  // so the ZMP reference over the window is the old one to the bit
  const GaitTimeline ta = makeGaitTimeline(old);
  const GaitTimeline tb = makeGaitTimeline(a);
  for (double s = t; s < t + 1.6; s += 0.005) {
    const GaitPhase& pa = ta.phases[phaseIndexAt(ta, s)];
    const GaitPhase& pb = tb.phases[phaseIndexAt(tb, s)];
    ASSERT_EQ(pa.type, pb.type) << s;
    ASSERT_EQ(pa.t_begin, pb.t_begin) << s;
  }
  // a longer horizon keeps more; none keeps the started ones alone
  EXPECT_EQ(replanFootsteps(old, 1, inPlaceDef(4, 0.7), t, 2.0).steps[3].single_support, 0.7);
  EXPECT_EQ(replanFootsteps(old, 1, inPlaceDef(4, 0.7), t, 1.8).steps[2].single_support, 1.0);
  EXPECT_EQ(replanFootsteps(old, 1, inPlaceDef(4, 0.7), t, 0.0).steps[1].single_support, 0.7);
  EXPECT_THROW(replanFootsteps(old, 1, inPlaceDef(4, 0.7), t, -1.0), std::invalid_argument);
}

TEST(FootstepReplan, StoppingKeepsTheStartedStepsAndClosesTheStance) {
  const FootstepPlan old = inPlaceWalk();
  const GaitDef def = inPlaceDef(4, 1.0);
  // in place the closing step is the other foot's step where it stands
  const FootstepPlan stop = stopFootsteps(old, 3, def, swingStart(2) + 0.2);
  ASSERT_EQ(stop.steps.size(), 4u);
  for (int k = 0; k < 4; ++k) expectSameStep(stop.steps[k], old.steps[k], k);
  // with the horizon: the steps in it, then the closing step
  const FootstepPlan later = stopFootsteps(old, 3, def, swingStart(2) + 0.2, 1.6);
  ASSERT_EQ(later.steps.size(), 5u);
  for (int k = 0; k < 5; ++k) expectSameStep(later.steps[k], old.steps[k], k);
  // a walk whose steps all lie in the horizon and end squared up ends as planned
  const FootstepPlan two = inPlaceWalk(2);
  const FootstepPlan same = stopFootsteps(two, 1, def, 2.0, 1.6);
  ASSERT_EQ(same.steps.size(), 2u);
  EXPECT_EQ(same.final_double_support, two.final_double_support);
  // a walk forward stopped after its second step: the other foot comes beside it
  GaitTiming timing;
  timing.t_start = 0.5;
  const auto start = standStart();
  const FootstepPlan forward = walkStraight(start.data(), 6, 0.1, 0.2, Side::Left, timing);
  const FootstepPlan closed = stopFootsteps(forward, 2, def, swingStart(1) + 0.5);
  ASSERT_EQ(closed.steps.size(), 3u);
  EXPECT_EQ(closed.steps[2].side, Side::Left);
  expectPoseNear(closed.steps[2].target, {Eigen::Vector2d(0.2, 0.1), 0.0}, 1e-12);
  EXPECT_EQ(closed.steps[2].single_support, def.single_support);
  // during the first shift: the first foot steps where it stands, as the walk would have
  const FootstepPlan first = stopFootsteps(old, 0, def, 1.0);
  ASSERT_EQ(first.steps.size(), 1u);
  expectSameStep(first.steps[0], old.steps[0], 0);
  EXPECT_EQ(first.t_start, old.t_start);
  // not walking: nothing to stop
  EXPECT_THROW(stopFootsteps(old, 0, def, 0.3), std::invalid_argument);
  FootstepPlan none = old;
  none.steps.clear();
  EXPECT_THROW(stopFootsteps(none, 0, def, 2.0), std::invalid_argument);
  try {
    stopFootsteps(old, 10, def, 20.0);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not walking"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::control
