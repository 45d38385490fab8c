#include "control/walking/gait_def.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::expectPoseNear;
using testing::standStart;

constexpr double kTol = 1e-12;

// the field of the first problem, or "" for a valid def
std::string firstProblemField(const GaitDef& def) {
  const std::vector<DefProblem> problems = gaitDefProblems(def);
  return problems.empty() ? "" : problems.front().field;
}

TEST(GaitDef, DefaultsAreValidAndFollowTheThesisTiming) {
  const GaitDef def = defaultGaitDef();
  EXPECT_TRUE(gaitDefProblems(def).empty());
  EXPECT_DOUBLE_EQ(def.single_support, 1.0);
  EXPECT_DOUBLE_EQ(def.double_support, 0.1);
  EXPECT_DOUBLE_EQ(def.wall_clearance, 0.35);
  EXPECT_DOUBLE_EQ(def.step_length, 0.1);
  EXPECT_FALSE(def.step_width.has_value());
}

TEST(GaitDef, NamesRoundTrip) {
  for (GaitPattern p : {GaitPattern::InPlace, GaitPattern::Forward, GaitPattern::Backward,
                        GaitPattern::SidewaysLeft, GaitPattern::SidewaysRight,
                        GaitPattern::TurnLeft, GaitPattern::TurnRight, GaitPattern::List}) {
    EXPECT_EQ(parseGaitPattern(toString(p)), p) << toString(p);
  }
  EXPECT_FALSE(parseGaitPattern("sideways").has_value());
  for (FirstFoot f : {FirstFoot::Auto, FirstFoot::Left, FirstFoot::Right}) {
    EXPECT_EQ(parseFirstFoot(toString(f)), f);
  }
  EXPECT_FALSE(parseFirstFoot("both").has_value());
}

TEST(GaitDef, ForwardOneMetreAtQuarterMetreStepsIsFiveSteps) {
  GaitDef def;
  def.pattern = GaitPattern::Forward;
  def.distance = 1.0;
  def.step_length = 0.25;
  EXPECT_EQ(gaitStepCount(def), 5);
  const auto start = standStart();
  const FootstepPlan plan = makeFootstepPlan(def, start.data());
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_NEAR(plan.steps.back().target.p_W.x(), 1.0, kTol);
  EXPECT_NEAR(plan.steps[3].target.p_W.x(), 1.0, kTol);
  EXPECT_DOUBLE_EQ(plan.t_start, def.start);
  // a distance that is not a multiple: the fewest equal steps no longer than step_length
  def.distance = 0.9;
  EXPECT_EQ(gaitStepCount(def), 5);
  const FootstepPlan shorter = makeFootstepPlan(def, start.data());
  EXPECT_NEAR(shorter.steps[0].target.p_W.x(), 0.225, kTol);
  EXPECT_NEAR(shorter.steps.back().target.p_W.x(), 0.9, kTol);
}

TEST(GaitDef, SidewaysDistanceIsCoveredInPairs) {
  GaitDef def;
  def.pattern = GaitPattern::SidewaysRight;
  def.distance = 0.25;
  def.step_length = 0.1;
  EXPECT_EQ(gaitStepCount(def), 6);
  const auto start = standStart();
  const FootstepPlan plan = makeFootstepPlan(def, start.data());
  EXPECT_EQ(plan.steps.front().side, Side::Right);  // the leading side opens the stance
  SolePose2 end[2];
  finalSoles(plan, end);
  EXPECT_NEAR(0.5 * (end[0].p_W.y() + end[1].p_W.y()), -0.25, kTol);
  EXPECT_NEAR(end[0].p_W.y() - end[1].p_W.y(), 0.2, kTol);
}

TEST(GaitDef, FirstFootIsTheLeadingSideUnlessOverridden) {
  GaitDef def;
  EXPECT_EQ(firstFoot(def), Side::Left);
  for (auto [pattern, side] : {std::pair{GaitPattern::Forward, Side::Left},
                               std::pair{GaitPattern::Backward, Side::Left},
                               std::pair{GaitPattern::SidewaysLeft, Side::Left},
                               std::pair{GaitPattern::SidewaysRight, Side::Right},
                               std::pair{GaitPattern::TurnLeft, Side::Left},
                               std::pair{GaitPattern::TurnRight, Side::Right}}) {
    def.pattern = pattern;
    EXPECT_EQ(firstFoot(def), side) << toString(pattern);
  }
  def.first_foot = FirstFoot::Left;
  EXPECT_EQ(firstFoot(def), Side::Left);
  def.pattern = GaitPattern::Forward;
  def.first_foot = FirstFoot::Right;
  const auto start = standStart();
  EXPECT_EQ(makeFootstepPlan(def, start.data()).steps.front().side, Side::Right);
}

TEST(GaitDef, TurnRightTurnsClockwiseByHalfTheStepsTimesTurn) {
  GaitDef def;
  def.pattern = GaitPattern::TurnRight;
  def.steps = 6;
  def.turn = 0.25;
  const auto start = standStart();
  SolePose2 end[2];
  finalSoles(makeFootstepPlan(def, start.data()), end);
  EXPECT_NEAR(end[0].yaw, -0.75, kTol);
  EXPECT_NEAR(end[1].yaw, -0.75, kTol);
}

TEST(GaitDef, StepWidthDefaultsToTheStartAndCanBeSet) {
  GaitDef def;
  def.pattern = GaitPattern::Forward;
  def.steps = 3;
  SolePose2 wide[2] = {{{0.0, 0.15}, 0.0}, {{0.0, -0.15}, 0.0}};
  SolePose2 end[2];
  finalSoles(makeFootstepPlan(def, wide), end);
  EXPECT_NEAR(end[0].p_W.y() - end[1].p_W.y(), 0.3, kTol);
  def.step_width = 0.24;
  finalSoles(makeFootstepPlan(def, wide), end);
  EXPECT_NEAR(end[0].p_W.y() - end[1].p_W.y(), 0.24, kTol);
}

TEST(GaitDef, ListTargetsAreInTheStartFrameAndInheritTheTiming) {
  GaitDef def;
  def.pattern = GaitPattern::List;
  def.double_support = 0.3;
  def.list = {{Side::Right, {{0.2, -0.1}, 0.1}, 0.8, std::nullopt},
              {Side::Left, {{0.2, 0.1}, 0.0}, std::nullopt, 0.0}};
  EXPECT_EQ(firstFoot(def), Side::Right);
  const SolePose2 X{{2.0, 1.0}, M_PI / 2.0};  // the robot stands at (2, 1) facing +y
  const auto origin = standStart();
  SolePose2 start[2];
  for (int i = 0; i < 2; ++i) start[i] = {X.toWorld(origin[i].p_W), X.yaw};
  const FootstepPlan plan = makeFootstepPlan(def, start);
  ASSERT_EQ(plan.steps.size(), 2u);
  expectPoseNear(plan.steps[0].target, {{2.1, 1.2}, M_PI / 2.0 + 0.1}, kTol);
  expectPoseNear(plan.steps[1].target, {{1.9, 1.2}, M_PI / 2.0}, kTol);
  EXPECT_DOUBLE_EQ(plan.steps[0].single_support, 0.8);
  EXPECT_DOUBLE_EQ(plan.steps[0].double_support, 0.3);
  EXPECT_DOUBLE_EQ(plan.steps[1].single_support, 1.0);
  EXPECT_DOUBLE_EQ(plan.steps[1].double_support, 0.0);
}

TEST(GaitDef, EachBadFieldIsNamed) {
  const auto bad = [](auto edit) {
    GaitDef def;
    edit(def);
    return firstProblemField(def);
  };
  EXPECT_EQ(bad([](GaitDef& d) { d.steps = 0; }), "steps");
  EXPECT_EQ(bad([](GaitDef& d) { d.steps = 5000; }), "steps");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::SidewaysLeft; d.steps = 3; }), "steps");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::TurnLeft; d.steps = 5; }), "steps");
  EXPECT_EQ(bad([](GaitDef& d) { d.distance = 1.0; }), "distance");  // in place
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::Forward; d.distance = -1.0; }), "distance");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::Forward; d.distance = 1e9; }), "distance");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::Forward; d.step_length = 0.0; }),
            "step_length");
  EXPECT_EQ(bad([](GaitDef& d) { d.step_width = 0.2; }), "step_width");  // in place
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::Forward; d.step_width = -0.2; }),
            "step_width");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::TurnLeft; d.turn = 0.0; }), "turn");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::TurnLeft; d.turn = 4.0; }), "turn");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::TurnLeft; d.turn_radius = -1.0; }),
            "turn_radius");
  EXPECT_EQ(bad([](GaitDef& d) { d.single_support = 0.0; }), "single_support");
  EXPECT_EQ(bad([](GaitDef& d) { d.double_support = -0.1; }), "double_support");
  EXPECT_EQ(bad([](GaitDef& d) { d.start = -1.0; }), "start");
  EXPECT_EQ(bad([](GaitDef& d) { d.initial_double_support = 0.0; }), "initial_double_support");
  EXPECT_EQ(bad([](GaitDef& d) { d.final_double_support = std::nan(""); }), "final_double_support");
  EXPECT_EQ(bad([](GaitDef& d) { d.wall_clearance = -0.1; }), "wall_clearance");
  EXPECT_EQ(bad([](GaitDef& d) { d.reach.width_max = 0.1; }), "reach.width_max");
  EXPECT_EQ(bad([](GaitDef& d) { d.reach.forward = -0.1; }), "reach.forward");
  EXPECT_EQ(bad([](GaitDef& d) { d.pattern = GaitPattern::List; }), "steps");
  EXPECT_EQ(bad([](GaitDef& d) {
              d.pattern = GaitPattern::List;
              d.list = {{Side::Left, {{0.0, 0.1}, 0.0}, std::nullopt, std::nullopt},
                        {Side::Right, {{0.0, -0.1}, 0.0}, -1.0, std::nullopt}};
            }),
            "steps[1].single_support");
  EXPECT_EQ(bad([](GaitDef& d) {
              d.pattern = GaitPattern::List;
              d.first_foot = FirstFoot::Left;
              d.list = {{Side::Left, {{0.0, 0.1}, 0.0}, std::nullopt, std::nullopt}};
            }),
            "first_foot");
  // the same problems make makeFootstepPlan throw, message "field: why"
  GaitDef def;
  def.single_support = -1.0;
  const auto start = standStart();
  try {
    makeFootstepPlan(def, start.data());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "single_support: must be finite and > 0 [s], got -1");
  }
}

}  // namespace
}  // namespace pushsim::control
