// The next step's timing chosen from the MPC's slack (step_timing.hpp): the given timing while
// the steps hold the walk, the longest quicker one that is enough after a push (checked against
// every candidate solved on a timeline made from scratch), never slower again, and nothing to
// retime when no step is left on the ground.
#include "control/walking/step_timing.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

// the walk of the planner's tests; step 1 (the right foot) swings over [2.6, 3.6] s on the left
// foot and step 2 lifts off next
struct Walk : testing::InPlaceWalk {
  void swingingStep1() { swinging(1); }
};

WalkingMpcPlanner planner() {
  WalkingMpcPlannerDef def;
  def.mpc.step_weight = 1000.0;
  def.mpc.double_support_scale = 0.5;
  return makeWalkingMpcPlanner(def);
}

// at 3.0 s, the CoM over the left sole's inside, moving at v [m/s]
WalkingMpcState at3s(const Eigen::Vector2d& v) {
  WalkingMpcState s;
  s.t = s.t_plan = 3.0;
  s.p_WCom = Eigen::Vector2d(0.0, 0.08);
  s.v_WCom = v;
  s.reference.p_WCom = Eigen::Vector2d(0.0, 0.08);
  s.reference.p_WZmp = Eigen::Vector2d(0.0, 0.1);
  return s;
}

// the slack the MPC needs from the measured state with step k's swing lasting `duration`, on a
// plan and timeline made from scratch and a fresh workspace
double slackWith(const WalkingMpcPlanner& p, const StepTimingWorkspace& timing, const Walk& w, const WalkingMpcState& s,
                 int k, double duration) {
  FootstepPlan live = w.plan;
  live.steps[static_cast<size_t>(k)].single_support = duration;
  const GaitTimeline tl = makeGaitTimeline(live);
  FootstepMpcInput in = makeFootstepMpcInput(*p.mpc);
  WalkingMpcState measured = s;
  measured.slack_free_samples = 0;
  fillWalkingMpcInput(p, w.plan, live, tl, w.phase, measured, std::nullopt, in);
  in.warm_start = false;
  for (int a = 0; a < 2; ++a) {
    in.x0_W(0, a) = s.p_WCom(a);
    in.x0_W(1, a) = s.v_WCom(a);
    in.x0_W(2, a) = s.reference.a_WCom(a);
  }
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(*timing.design);
  FootstepMpcResult r = makeFootstepMpcResult(*timing.design);
  solveFootstepMpc(*timing.design, in, ws, r);
  EXPECT_EQ(r.status, FootstepMpcStatus::Optimal);
  return r.max_slack;
}

TEST(StepTiming, AWalkTheStepsHoldKeepsTheGivenTiming) {
  Walk w;
  w.swingingStep1();
  const WalkingMpcPlanner p = planner();
  StepTimingWorkspace ws = makeStepTimingWorkspace(StepTimingDef{}, p.def.mpc);
  const StepTimingDef def;
  const StepTimingChoice c =
      chooseStepTiming(def, p, ws, w.plan, w.plan, w.timeline, w.phase, at3s({0.0, 0.0}), std::nullopt, 1.0);
  EXPECT_EQ(c.step, 2);
  EXPECT_EQ(c.single_support, 1.0);
  EXPECT_LE(c.given_slack, def.slack_tolerance);
  EXPECT_EQ(c.slack, c.given_slack);
  EXPECT_EQ(c.solves, 1);  // the given timing is enough: nothing else is tried
}

// a push to the left while the left foot carries: only the left foot's next step can catch it,
// and it lands 1.7 s later with the given timing
TEST(StepTiming, APushTheGivenTimingCannotHoldQuickensTheNextStep) {
  Walk w;
  w.swingingStep1();
  const WalkingMpcPlanner p = planner();
  StepTimingWorkspace ws = makeStepTimingWorkspace(StepTimingDef{}, p.def.mpc);
  StepTimingDef def;
  def.candidates = 5;  // 1.0, 0.875, 0.75, 0.625, 0.5 s
  const WalkingMpcState s = at3s({0.0, 0.35});
  const StepTimingChoice c = chooseStepTiming(def, p, ws, w.plan, w.plan, w.timeline, w.phase, s, std::nullopt, 1.0);
  ASSERT_EQ(c.step, 2);
  EXPECT_LT(c.single_support, 1.0);
  EXPECT_GT(c.given_slack, def.slack_tolerance);
  EXPECT_LT(c.slack, c.given_slack);
  // the choice is the longest candidate that is enough, or the least slack when none is
  std::vector<double> slack;
  for (int i = 0; i < def.candidates; ++i) slack.push_back(slackWith(p, ws, w, s, 2, 1.0 - 0.125 * i));
  EXPECT_NEAR(c.given_slack, slack[0], 1e-9);
  int expected = -1;
  for (int i = 0; i < def.candidates && expected < 0; ++i) {
    if (slack[static_cast<size_t>(i)] <= def.slack_tolerance) expected = i;
  }
  if (expected < 0) {
    expected = 0;
    for (int i = 1; i < def.candidates; ++i) {
      if (slack[static_cast<size_t>(i)] < slack[static_cast<size_t>(expected)]) expected = i;
    }
  }
  EXPECT_NEAR(c.single_support, 1.0 - 0.125 * expected, 1e-12);
  EXPECT_NEAR(c.slack, slack[static_cast<size_t>(expected)], 1e-9);
  EXPECT_EQ(c.solves, expected + 1 < def.candidates && slack[static_cast<size_t>(expected)] <= def.slack_tolerance
                          ? expected + 1
                          : def.candidates);
  // slack does not grow as the step quickens (1.0 and 0.875 s both take the weight after the
  // horizon's end, 4.6 s, and need the same)
  for (int i = 1; i <= expected; ++i) EXPECT_LE(slack[static_cast<size_t>(i)], slack[static_cast<size_t>(i - 1)]);
}

// a push the whole sole holds: the walk's 0.1-scaled box needs slack for it whatever the timing,
// so a timing judged on that box quickens the step; judged on the sole (the default) it keeps it
TEST(StepTiming, APushTheWholeSoleHoldsKeepsTheGivenTiming) {
  Walk w;
  w.swingingStep1();
  const WalkingMpcPlanner p = planner();
  const WalkingMpcState s = at3s({0.0, 0.1});
  StepTimingDef sole;
  StepTimingWorkspace ws_sole = makeStepTimingWorkspace(sole, p.def.mpc);
  const StepTimingChoice kept = chooseStepTiming(sole, p, ws_sole, w.plan, w.plan, w.timeline, w.phase, s, std::nullopt, 1.0);
  EXPECT_EQ(kept.single_support, 1.0);
  EXPECT_LE(kept.given_slack, sole.slack_tolerance);
  StepTimingDef box = sole;
  box.support_scale = p.def.mpc.support_scale;
  StepTimingWorkspace ws_box = makeStepTimingWorkspace(box, p.def.mpc);
  const StepTimingChoice quick = chooseStepTiming(box, p, ws_box, w.plan, w.plan, w.timeline, w.phase, s, std::nullopt, 1.0);
  EXPECT_GT(quick.given_slack, box.slack_tolerance);
  EXPECT_LT(quick.single_support, 1.0);
}

TEST(StepTiming, AQuickenedStepIsNotSlowedAgain) {
  Walk w;
  w.swingingStep1();
  FootstepPlan live = w.plan;
  live.steps[2].single_support = 0.5;
  GaitTimeline tl = makeGaitTimeline(live);
  const WalkingMpcPlanner p = planner();
  StepTimingWorkspace ws = makeStepTimingWorkspace(StepTimingDef{}, p.def.mpc);
  const StepTimingChoice c =
      chooseStepTiming(StepTimingDef{}, p, ws, w.plan, live, tl, w.phase, at3s({0.0, 0.0}), std::nullopt, 1.0);
  EXPECT_EQ(c.step, 2);
  EXPECT_EQ(c.single_support, 0.5);
  EXPECT_EQ(c.solves, 1);
}

TEST(StepTiming, NothingIsRetimedWithoutAStepOnTheGround) {
  Walk w;
  const WalkingMpcPlanner p = planner();
  StepTimingWorkspace ws = makeStepTimingWorkspace(StepTimingDef{}, p.def.mpc);
  const StepTimingDef def;
  const WalkingMpcState s = at3s({0.0, 0.35});
  // the last step swings
  WalkingPhaseState last = w.phase;
  last.support = standingOn(Side::Left);
  last.swing_step = 3;
  last.next_step = 4;
  EXPECT_EQ(chooseStepTiming(def, p, ws, w.plan, w.plan, w.timeline, last, s, std::nullopt, 1.0).step, -1);
  // a given swing already at the minimum
  w.swingingStep1();
  EXPECT_EQ(chooseStepTiming(def, p, ws, w.plan, w.plan, w.timeline, w.phase, s, std::nullopt, 0.5).step, -1);
  // the feet stay down
  FootstepPlan shifting = w.plan;
  shifting.lift_feet = false;
  EXPECT_EQ(chooseStepTiming(def, p, ws, w.plan, shifting, w.timeline, w.phase, s, std::nullopt, 1.0).step, -1);
}

TEST(StepTiming, BadDefsNameTheirField) {
  StepTimingDef d;
  d.min_single_support = 0.0;
  EXPECT_THROW(validateStepTimingDef(d), std::invalid_argument);
  d = StepTimingDef{};
  d.candidates = 1;
  try {
    validateStepTimingDef(d);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("StepTimingDef.candidates"), std::string::npos);
  }
  d = StepTimingDef{};
  d.slack_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validateStepTimingDef(d), std::invalid_argument);
  d = StepTimingDef{};
  d.support_scale = 1.5;
  EXPECT_THROW(validateStepTimingDef(d), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
