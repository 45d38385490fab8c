#include "control/walking/gait_timeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::expectPoseNear;
using testing::standStart;
using Type = GaitPhaseType;
using WB = WeightBearing;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTol = 1e-12;

GaitTiming thesisTiming(double t_start = 1.0) {
  GaitTiming t;
  t.t_start = t_start;
  return t;  // single 1.0 s, double 0.1 s, initial and final 1.0 s
}

// four steps in place from the left, thesis timing, starting at 1 s
GaitTimeline inPlaceTimeline(int steps = 4) {
  const auto start = standStart();
  return makeGaitTimeline(walkInPlace(start.data(), steps, Side::Left, thesisTiming()));
}

TEST(GaitTimeline, PhaseNamesRoundTrip) {
  for (Type t : {Type::DoubleSupport, Type::LeftSingleSupport, Type::RightSingleSupport}) {
    EXPECT_EQ(parseGaitPhaseType(toString(t)), t);
  }
  EXPECT_EQ(std::string(toString(Type::LeftSingleSupport)), "left_single_support");
  EXPECT_FALSE(parseGaitPhaseType("single_support").has_value());
  EXPECT_TRUE(isStance(Type::LeftSingleSupport, Side::Left));
  EXPECT_FALSE(isStance(Type::LeftSingleSupport, Side::Right));
  EXPECT_EQ(swingSide(Type::LeftSingleSupport), Side::Right);
  EXPECT_EQ(swingSide(Type::RightSingleSupport), Side::Left);
  EXPECT_FALSE(swingSide(Type::DoubleSupport).has_value());
}

TEST(GaitTimeline, PhasesTileTheTimeLineWithTheirStepsAndOccurrences) {
  const GaitTimeline tl = inPlaceTimeline();
  struct Expected {
    Type type;
    double t_begin, t_end;
    int step, occurrence;
    WB from, to;
  };
  const Type DS = Type::DoubleSupport, L = Type::LeftSingleSupport, R = Type::RightSingleSupport;
  // the left foot swings first, so the first single support stands on the right
  const Expected expected[] = {
      {DS, -kInf, 1.0, -1, 0, WB::Both, WB::Both},       {DS, 1.0, 2.0, -1, 1, WB::Both, WB::Right},
      {R, 2.0, 3.0, 0, 1, WB::Right, WB::Right},        {DS, 3.0, 3.1, 0, 2, WB::Right, WB::Left},
      {L, 3.1, 4.1, 1, 1, WB::Left, WB::Left},          {DS, 4.1, 4.2, 1, 3, WB::Left, WB::Right},
      {R, 4.2, 5.2, 2, 2, WB::Right, WB::Right},        {DS, 5.2, 5.3, 2, 4, WB::Right, WB::Left},
      {L, 5.3, 6.3, 3, 2, WB::Left, WB::Left},          {DS, 6.3, 6.4, 3, 5, WB::Left, WB::Left},
      {DS, 6.4, 7.4, 4, 6, WB::Left, WB::Both},         {DS, 7.4, kInf, 4, 0, WB::Both, WB::Both},
  };
  ASSERT_EQ(tl.phases.size(), std::size(expected));
  for (std::size_t i = 0; i < tl.phases.size(); ++i) {
    SCOPED_TRACE(i);
    const GaitPhase& p = tl.phases[i];
    const Expected& e = expected[i];
    EXPECT_EQ(p.type, e.type);
    for (const auto& [actual, wanted] : {std::pair{p.t_begin, e.t_begin}, std::pair{p.t_end, e.t_end}}) {
      if (std::isinf(wanted)) {
        EXPECT_EQ(actual, wanted);
      } else {
        EXPECT_NEAR(actual, wanted, kTol);
      }
    }
    EXPECT_EQ(p.step, e.step);
    EXPECT_EQ(p.occurrence, e.occurrence);
    EXPECT_EQ(p.weight_from, e.from);
    EXPECT_EQ(p.weight_to, e.to);
    EXPECT_EQ(p.standing, i == 0 || i + 1 == tl.phases.size());
    // contiguous: each phase begins exactly where the one before ends
    if (i > 0) {
      EXPECT_EQ(p.t_begin, tl.phases[i - 1].t_end);
    }
  }
  EXPECT_DOUBLE_EQ(tl.t_start, 1.0);
  EXPECT_NEAR(tl.t_end, 7.4, kTol);
}

TEST(GaitTimeline, SolesAtEachPhaseStartAndEndFollowTheSteps) {
  const auto start = standStart();
  const FootstepPlan plan = walkStraight(start.data(), 5, 0.2, 0.2, Side::Left, thesisTiming(0.0));
  const GaitTimeline tl = makeGaitTimeline(plan);
  expectPoseNear(tl.phases.front().sole[0], start[0], 0.0);
  expectPoseNear(tl.phases.front().sole[1], start[1], 0.0);
  for (std::size_t i = 0; i < tl.phases.size(); ++i) {
    const GaitPhase& p = tl.phases[i];
    for (int f = 0; f < 2; ++f) {
      if (i > 0) expectPoseNear(p.sole[f], tl.phases[i - 1].sole_end[f], 0.0);
      const bool swings = swingSide(p.type) && index(*swingSide(p.type)) == f;
      if (swings) {
        // a swing phase ends with its foot on the step's target
        expectPoseNear(p.sole_end[f], plan.steps[p.step].target, 0.0);
      } else {
        expectPoseNear(p.sole_end[f], p.sole[f], 0.0);
      }
    }
  }
  SolePose2 end[2];
  finalSoles(plan, end);
  expectPoseNear(tl.phases.back().sole[0], end[0], 0.0);
  expectPoseNear(tl.phases.back().sole[1], end[1], 0.0);
}

TEST(GaitTimeline, ZeroDoubleSupportsAreLeftOut) {
  const auto start = standStart();
  GaitTiming timing = thesisTiming();
  timing.double_support = 0.0;
  const GaitTimeline tl = makeGaitTimeline(walkInPlace(start.data(), 3, Side::Left, timing));
  // standing, initial, 3 swings, final, standing
  ASSERT_EQ(tl.phases.size(), 7u);
  EXPECT_EQ(tl.phases[2].type, Type::RightSingleSupport);
  EXPECT_EQ(tl.phases[3].type, Type::LeftSingleSupport);
  EXPECT_EQ(tl.phases[4].type, Type::RightSingleSupport);
  EXPECT_EQ(tl.phases[4].occurrence, 2);
  EXPECT_EQ(tl.phases[5].occurrence, 2);  // the final double support is the second
  EXPECT_EQ(tl.phases[3].t_begin, tl.phases[2].t_end);
}

// a step retimed while walking (step_timing.hpp): the timeline rewritten in place has the very
// times of the retimed plan's own timeline, and keeps its soles, steps and occurrences
TEST(GaitTimeline, RetimingGivesTheRetimedPlansTimesBitForBit) {
  const auto start = standStart();
  const FootstepPlan plan = walkInPlace(start.data(), 4, Side::Left, thesisTiming());
  GaitTimeline tl = makeGaitTimeline(plan);
  const GaitTimeline before = tl;
  FootstepPlan quick = plan;
  quick.steps[2].single_support = 0.6;
  quick.steps[1].double_support = 0.15;
  quick.t_start = 1.3;
  retimeGaitTimeline(quick, tl);
  const GaitTimeline made = makeGaitTimeline(quick);
  ASSERT_EQ(tl.phases.size(), made.phases.size());
  for (size_t i = 0; i < tl.phases.size(); ++i) {
    EXPECT_EQ(tl.phases[i].t_begin, made.phases[i].t_begin) << i;
    EXPECT_EQ(tl.phases[i].t_end, made.phases[i].t_end) << i;
    EXPECT_EQ(tl.phases[i].occurrence, before.phases[i].occurrence) << i;
    EXPECT_EQ(tl.phases[i].step, before.phases[i].step) << i;
    expectPoseNear(tl.phases[i].sole_end[0], before.phases[i].sole_end[0], 0.0);
  }
  EXPECT_EQ(tl.t_start, 1.3);
  EXPECT_EQ(tl.t_end, made.t_end);
  EXPECT_NEAR(tl.t_end, before.t_end + 0.3 - 0.4 + 0.05, kTol);
  // and back: the given plan gives the given times again
  retimeGaitTimeline(plan, tl);
  for (size_t i = 0; i < tl.phases.size(); ++i) EXPECT_EQ(tl.phases[i].t_end, before.phases[i].t_end) << i;
}

TEST(GaitTimeline, RetimingRefusesAPlanWithOtherPhases) {
  const auto start = standStart();
  const FootstepPlan plan = walkInPlace(start.data(), 4, Side::Left, thesisTiming());
  GaitTimeline tl = makeGaitTimeline(plan);
  FootstepPlan longer = walkInPlace(start.data(), 5, Side::Left, thesisTiming());
  EXPECT_THROW(retimeGaitTimeline(longer, tl), std::invalid_argument);
  // as many phases, but the double support after step 1 is gone and one after step 2 is new:
  // caught by the phases' steps
  FootstepPlan gap = plan;
  gap.steps[1].double_support = 0.0;
  GaitTimeline tl_gap = makeGaitTimeline(gap);
  FootstepPlan moved = plan;
  moved.steps[2].double_support = 0.0;
  ASSERT_EQ(makeGaitTimeline(moved).phases.size(), tl_gap.phases.size());
  EXPECT_THROW(retimeGaitTimeline(moved, tl_gap), std::invalid_argument);
  FootstepPlan bad = plan;
  bad.steps[0].single_support = 0.0;
  EXPECT_THROW(retimeGaitTimeline(bad, tl), std::invalid_argument);
  bad.steps[0].single_support = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(retimeGaitTimeline(bad, tl), std::invalid_argument);
}

TEST(GaitTimeline, ABoundaryBelongsToTheLaterPhase) {
  const GaitTimeline tl = inPlaceTimeline();
  for (std::size_t i = 1; i < tl.phases.size(); ++i) {
    const double tb = tl.phases[i].t_begin;
    EXPECT_EQ(phaseIndexAt(tl, tb), static_cast<int>(i)) << i;
    EXPECT_EQ(phaseIndexAt(tl, std::nextafter(tb, -kInf)), static_cast<int>(i) - 1) << i;
  }
  EXPECT_EQ(phaseIndexAt(tl, -kInf), 0);
  EXPECT_EQ(phaseIndexAt(tl, -1e9), 0);
  EXPECT_EQ(phaseIndexAt(tl, 1e9), static_cast<int>(tl.phases.size()) - 1);
  EXPECT_EQ(phaseIndexAt(tl, kInf), static_cast<int>(tl.phases.size()) - 1);
}

TEST(GaitTimeline, LookupFromAnyHintAgreesWithTheBinarySearch) {
  const GaitTimeline tl = inPlaceTimeline(6);
  const int n = static_cast<int>(tl.phases.size());
  for (double t = -1.0; t < 12.0; t += 0.0137) {
    const int expected = phaseIndexAt(tl, t);
    for (int hint = -2; hint <= n + 1; ++hint) EXPECT_EQ(phaseIndexFrom(tl, hint, t), expected);
  }
  for (const GaitPhase& p : tl.phases) {
    if (std::isfinite(p.t_begin)) {
      EXPECT_EQ(phaseIndexFrom(tl, 0, p.t_begin), phaseIndexAt(tl, p.t_begin));
    }
  }
}

TEST(GaitTimeline, TriggersResolveToAFractionOfTheNamedOccurrence) {
  const GaitTimeline tl = inPlaceTimeline(6);  // left swings at steps 0, 2, 4
  // the third left single support is step 5's swing: right swings while the left stands
  const GaitPhase& third = tl.phases[phaseIndexAt(tl, resolvePhaseTrigger(tl, {Type::LeftSingleSupport, 0.4, 3}))];
  EXPECT_EQ(third.type, Type::LeftSingleSupport);
  EXPECT_EQ(third.occurrence, 3);
  EXPECT_EQ(third.step, 5);
  EXPECT_NEAR(resolvePhaseTrigger(tl, {Type::LeftSingleSupport, 0.4, 3}),
              third.t_begin + 0.4 * (third.t_end - third.t_begin), kTol);
  // 1 s standing + 1 s shift, then (1 + 0.1) s per step: step 5 begins at 2 + 5 * 1.1
  EXPECT_NEAR(resolvePhaseTrigger(tl, {Type::LeftSingleSupport, 0.0, 3}), 7.5, kTol);
  EXPECT_NEAR(resolvePhaseTrigger(tl, {Type::RightSingleSupport, 1.0, 1}), 3.0, kTol);
  EXPECT_NEAR(resolvePhaseTrigger(tl, {Type::DoubleSupport, 0.5, 1}), 1.5, kTol);
  try {
    resolvePhaseTrigger(tl, {Type::LeftSingleSupport, 0.4, 4});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "phase trigger: there is no left_single_support 4: the gait has 3");
  }
  EXPECT_THROW(resolvePhaseTrigger(tl, {Type::LeftSingleSupport, 1.2, 1}), std::invalid_argument);
  EXPECT_THROW(resolvePhaseTrigger(tl, {Type::LeftSingleSupport, -0.1, 1}), std::invalid_argument);
  EXPECT_THROW(resolvePhaseTrigger(tl, {Type::LeftSingleSupport, 0.5, 0}), std::invalid_argument);
}

TEST(GaitTimeline, StanceSwingProgressAndTouchdownAtAnyTime) {
  const GaitTimeline tl = inPlaceTimeline();
  // before the walk and in double support both feet stand
  for (double t : {0.0, 1.5, 3.05, 7.0, 100.0}) {
    EXPECT_TRUE(inStanceAt(tl, t, Side::Left)) << t;
    EXPECT_TRUE(inStanceAt(tl, t, Side::Right)) << t;
    EXPECT_FALSE(swingSideAt(tl, t).has_value()) << t;
    EXPECT_EQ(swingProgressAt(tl, t), 0.0) << t;
  }
  // step 0: the left foot swings over [2, 3)
  EXPECT_FALSE(inStanceAt(tl, 2.5, Side::Left));
  EXPECT_TRUE(inStanceAt(tl, 2.5, Side::Right));
  EXPECT_EQ(swingSideAt(tl, 2.5), Side::Left);
  EXPECT_EQ(swingProgressAt(tl, 2.0), 0.0);
  EXPECT_NEAR(swingProgressAt(tl, 2.25), 0.25, kTol);
  EXPECT_NEAR(swingProgressAt(tl, std::nextafter(3.0, 0.0)), 1.0, 1e-12);
  EXPECT_EQ(swingSideAt(tl, 3.15), Side::Right);
  // the next touchdown: this swing's end, or the next swing's once the foot is down
  EXPECT_NEAR(nextTouchdownAt(tl, 0.0), 3.0, kTol);
  EXPECT_NEAR(nextTouchdownAt(tl, 2.5), 3.0, kTol);
  EXPECT_NEAR(nextTouchdownAt(tl, 3.0), 4.1, kTol);  // touchdown itself is double support
  const double last_touchdown = tl.phases[8].t_end;  // step 3's
  EXPECT_NEAR(last_touchdown, 6.3, kTol);
  EXPECT_EQ(nextTouchdownAt(tl, 6.0), last_touchdown);
  EXPECT_EQ(nextTouchdownAt(tl, last_touchdown), kInf);
}

TEST(GaitTimeline, FractionsOfBoundedAndStandingPhases) {
  const GaitTimeline tl = inPlaceTimeline();
  EXPECT_NEAR(phaseFraction(tl.phases[1], 1.25), 0.25, kTol);
  EXPECT_EQ(phaseFraction(tl.phases[1], 0.0), 0.0);
  EXPECT_EQ(phaseFraction(tl.phases[1], 5.0), 1.0);
  EXPECT_EQ(phaseFraction(tl.phases.front(), 0.5), 0.0);
  EXPECT_EQ(phaseFraction(tl.phases.back(), 50.0), 0.0);
}

TEST(GaitTimeline, BadTimingsNameTheStep) {
  const auto start = standStart();
  FootstepPlan plan = walkInPlace(start.data(), 4, Side::Left, thesisTiming());
  plan.steps[2].single_support = 0.0;
  try {
    makeGaitTimeline(plan);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "step 2 (left): single_support 0 s must be finite and > 0");
  }
  // no steps is no error (a robot that stands), but other findings still are
  plan.steps.clear();
  plan.initial_double_support = -1.0;
  EXPECT_THROW(makeGaitTimeline(plan), std::invalid_argument);
}

// a plan without steps: one standing phase over the whole time line, the ZMP between the feet
TEST(GaitTimeline, APlanWithoutStepsStands) {
  const auto start = standStart();
  FootstepPlan plan = walkInPlace(start.data(), 2, Side::Left, thesisTiming());
  plan.steps.clear();
  const GaitTimeline tl = makeGaitTimeline(plan);
  ASSERT_EQ(tl.phases.size(), 1u);
  const GaitPhase& p = tl.phases[0];
  EXPECT_TRUE(p.standing);
  EXPECT_EQ(p.type, GaitPhaseType::DoubleSupport);
  EXPECT_EQ(p.step, -1);
  EXPECT_EQ(p.t_begin, -kInf);
  EXPECT_EQ(p.t_end, kInf);
  EXPECT_EQ(p.weight_from, WeightBearing::Both);
  EXPECT_EQ(p.weight_to, WeightBearing::Both);
  EXPECT_EQ(tl.t_start, plan.t_start);
  EXPECT_EQ(tl.t_end, plan.t_start);
  for (const double t : {-1e9, 0.0, 1.0, 1e9}) {
    EXPECT_EQ(phaseIndexAt(tl, t), 0);
    EXPECT_EQ(phaseIndexFrom(tl, 5, t), 0);
    EXPECT_TRUE(inStanceAt(tl, t, Side::Left));
    EXPECT_TRUE(inStanceAt(tl, t, Side::Right));
    EXPECT_FALSE(swingSideAt(tl, t).has_value());
  }
  EXPECT_EQ(nextTouchdownAt(tl, 0.0), kInf);
  EXPECT_THROW(resolvePhaseTrigger(tl, {GaitPhaseType::LeftSingleSupport, 0.5, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
