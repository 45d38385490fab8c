// The footstep MPC as the walking controller's planner: the schedule it reads off the gait
// timeline, which steps it previews and moves, the frozen swing, failures, and the reference
// it hands to the 1 kHz loop.
#include "control/walking/walking_mpc_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

using Walk = testing::InPlaceWalk;

WalkingMpcPlanner defaultPlanner() {
  WalkingMpcPlannerDef def;
  def.mpc.step_weight = 1000.0;
  def.mpc.double_support_scale = 0.5;
  return makeWalkingMpcPlanner(def);
}

// the state at t_plan: the CoM at rest over `p` [m]
WalkingMpcState restingAt(double t_plan, const Eigen::Vector2d& p) {
  WalkingMpcState s;
  s.t = t_plan;
  s.t_plan = t_plan;
  s.p_WCom = p;
  s.reference.p_WCom = p;
  s.reference.p_WZmp = p;
  return s;
}

std::vector<int> schedule(const WalkingMpcPlanner& p) {
  return std::vector<int>(p.input.support.data(), p.input.support.data() + p.input.support.size());
}

TEST(WalkingMpcPlanner, InTheInitialDoubleSupportTheWeightIsOnBothFeetThenTheStance) {
  Walk w;
  w.standing(0);
  WalkingMpcPlanner p = defaultPlanner();
  FootstepPlan live = w.plan;
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, restingAt(1.0, {0.04, 0.0}), std::nullopt);
  // samples at 1.1 .. 2.6 s, each read 0.05 s later: the initial double support to 1.4, the
  // right sole through the first swing and the double support after it, then the left foot's
  // first step, previewed
  std::vector<int> expected(16, kMpcRightSole);
  for (int i = 0; i < 4; ++i) expected[static_cast<size_t>(i)] = kMpcBothSoles;
  expected[15] = 0;
  EXPECT_EQ(schedule(p), expected);
  ASSERT_EQ(p.input.num_steps, 1);
  EXPECT_EQ(p.input.steps[0].side, Side::Left);
  EXPECT_EQ(p.input.steps[0].reach_from, kMpcRightSole);
  EXPECT_EQ(p.input.steps[0].id, 0);
  EXPECT_EQ(p.result.status, FootstepMpcStatus::Optimal);
}

TEST(WalkingMpcPlanner, DuringASwingTheLandedFootIsASoleAndTheSwingingOneIsPreviewed) {
  Walk w;
  w.swinging(1);  // the right foot, over [2.6, 3.6]; the left carries
  WalkingMpcPlanner p = defaultPlanner();
  FootstepPlan live = w.plan;
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, restingAt(3.0, {0.04, 0.08}), std::nullopt);
  // 3.1 .. 3.6 s on the left sole (the swing, then the double support read 0.05 s on: 3.65 is
  // still in it), 3.7 .. 4.6 s on step 1 where it lands
  std::vector<int> expected(16, 0);
  for (int i = 0; i < 6; ++i) expected[static_cast<size_t>(i)] = kMpcLeftSole;
  EXPECT_EQ(schedule(p), expected);
  ASSERT_EQ(p.input.num_steps, 1);
  EXPECT_EQ(p.input.steps[0].side, Side::Right);
  EXPECT_EQ(p.input.steps[0].id, 1);
  EXPECT_EQ(p.first_step, 1);
  ASSERT_EQ(p.result.status, FootstepMpcStatus::Optimal);
  // only the previewed step moves, to where the MPC put it; the landed and later ones stay
  EXPECT_EQ(live.steps[1].target.p_W, Eigen::Vector2d(p.result.p_WStep.col(0)));
  for (const int k : {0, 2, 3}) {
    EXPECT_EQ(live.steps[static_cast<size_t>(k)].target.p_W, w.plan.steps[static_cast<size_t>(k)].target.p_W);
  }
  // with the step weight it lands near its nominal place, at most at the reach from the stance
  EXPECT_LT((live.steps[1].target.p_W - w.plan.steps[1].target.p_W).norm(), 0.02);
}

TEST(WalkingMpcPlanner, TheLastStepIsPlacedWithTheStanceItCloses) {
  Walk w;
  w.swinging(3);  // the right foot, the last step, over [4.8, 5.8]
  WalkingMpcPlanner p = defaultPlanner();
  FootstepPlan live = w.plan;
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, restingAt(5.5, {0.04, 0.08}), std::nullopt);
  // 5.6 .. 5.8 s on the left sole, then the final double support and standing on both feet,
  // the last step among them
  std::vector<int> expected(16, mpcBothAfterStep(0));
  for (int i = 0; i < 3; ++i) expected[static_cast<size_t>(i)] = kMpcLeftSole;
  EXPECT_EQ(schedule(p), expected);
  EXPECT_EQ(p.input.num_steps, 1);
  EXPECT_EQ(p.result.status, FootstepMpcStatus::Optimal);
  // once it has landed, both soles where they stand
  w.standing(4);
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, restingAt(6.0, {0.04, 0.0}), std::nullopt);
  EXPECT_EQ(schedule(p), std::vector<int>(16, kMpcBothSoles));
  EXPECT_EQ(p.input.num_steps, 0);
  EXPECT_EQ(p.result.status, FootstepMpcStatus::Optimal);
  EXPECT_LT(p.result.max_slack, 1e-6);
}

TEST(WalkingMpcPlanner, TheSwingAboutToLandKeepsItsTarget) {
  Walk w;
  w.swinging(1);
  WalkingMpcPlanner p = defaultPlanner();
  FootstepPlan live = w.plan;
  live.steps[1].target.p_W = Eigen::Vector2d(0.03, -0.12);
  // 0.1 s before the planned touchdown at 3.6 s, inside freeze_before = 0.2 s; a CoM moving
  // right would otherwise pull the step out
  WalkingMpcState s = restingAt(3.5, {0.04, 0.05});
  s.v_WCom = Eigen::Vector2d(0.0, -0.3);
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, s, std::nullopt);
  ASSERT_EQ(p.result.status, FootstepMpcStatus::Optimal);
  EXPECT_EQ(live.steps[1].target.p_W, Eigen::Vector2d(0.03, -0.12));
  EXPECT_EQ(p.frozen_step, 1);
  // earlier the same push moves it
  Walk w2;
  w2.swinging(1);
  WalkingMpcPlanner q = defaultPlanner();
  FootstepPlan live2 = w2.plan;
  s.t = s.t_plan = 3.0;
  planWalkingMpc(q, w2.plan, live2, w2.timeline, w2.phase, s, std::nullopt);
  ASSERT_EQ(q.result.status, FootstepMpcStatus::Optimal);
  EXPECT_LT(live2.steps[1].target.p_W.y(), w2.plan.steps[1].target.p_W.y() - 0.005);
}

TEST(WalkingMpcPlanner, AWallKeepsTheStepsAway) {
  Walk w;
  w.swinging(0);  // the left foot, towards a wall 0.4 m to the left
  WalkingMpcPlanner p = defaultPlanner();
  FootstepPlan live = w.plan;
  const WallLine wall{{0.0, 0.4}, {0.0, -1.0}};
  // pushed towards the wall
  WalkingMpcState s = restingAt(1.7, {0.04, -0.06});
  s.v_WCom = Eigen::Vector2d(0.0, 0.6);
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, s, wall);
  ASSERT_EQ(p.result.status, FootstepMpcStatus::Optimal);
  // the nominal foothold (y = 0.1) is inside the 0.35 m clearance of the wall at y = 0.4: the
  // push would take the step out, the wall stops it on the clearance
  EXPECT_GE(wallDistance(wall, live.steps[0].target.p_W), p.mpc->def.wall_clearance - 1e-9);
  EXPECT_NEAR(live.steps[0].target.p_W.y(), 0.4 - p.mpc->def.wall_clearance, 1e-6);
}

TEST(WalkingMpcPlanner, AFailedSolveIsCountedAndMovesNothing) {
  Walk w;
  w.swinging(1);
  WalkingMpcPlanner p = defaultPlanner();
  FootstepPlan live = w.plan;
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, restingAt(3.0, {0.04, 0.08}), std::nullopt);
  ASSERT_TRUE(p.has_plan);
  const FootstepPlan before = live;
  const double t_solved = p.t_plan_solved;
  WalkingMpcState bad = restingAt(3.1, {0.04, 0.08});
  bad.v_WCom.x() = std::nan("");
  EXPECT_EQ(planWalkingMpc(p, w.plan, live, w.timeline, w.phase, bad, std::nullopt),
            FootstepMpcStatus::InvalidInput);
  EXPECT_EQ(p.failures, 1);
  EXPECT_EQ(p.consecutive_failures, 1);
  for (size_t k = 0; k < live.steps.size(); ++k) EXPECT_EQ(live.steps[k].target.p_W, before.steps[k].target.p_W);
  // the reference goes on along the last optimal plan
  EXPECT_EQ(p.t_plan_solved, t_solved);
  const ComZmp2 a = walkingMpcReferenceAt(p, t_solved + 0.25);
  const ComZmp2 b = footstepMpcPlanAt(*p.mpc, p.plan, 0.25);
  EXPECT_EQ(a.p_WCom, b.p_WCom);
  // and the next good solve resets the run of failures
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, restingAt(3.2, {0.04, 0.08}), std::nullopt);
  EXPECT_EQ(p.consecutive_failures, 0);
  EXPECT_EQ(p.solves, 3);
}

// the measured state weighs in only while the next movable step lands within the horizon
TEST(WalkingMpcPlanner, TheMeasuredStateCountsWhileAMovableStepLandsSoon) {
  WalkingMpcPlannerDef def;
  def.state_feedback = 0.5;
  def.feedback_horizon = 0.6;
  WalkingMpcState s = restingAt(0.0, {0.04, 0.0});
  s.p_WCom = Eigen::Vector2d(0.06, 0.01);  // measured 2 cm ahead, 1 cm left of the reference
  s.v_WCom = Eigen::Vector2d(0.2, 0.0);
  {
    // the initial double support at 1.0 s: step 0 lands at 2.5 s, 1.5 s away
    Walk w;
    w.standing(0);
    WalkingMpcPlanner p = makeWalkingMpcPlanner(def);
    FootstepPlan live = w.plan;
    s.t = s.t_plan = 1.0;
    planWalkingMpc(p, w.plan, live, w.timeline, w.phase, s, std::nullopt);
    EXPECT_EQ(p.input.x0_W(0, 0), 0.04);
    EXPECT_EQ(p.input.x0_W(1, 0), 0.0);
  }
  {
    // step 1 swings and lands at 3.6 s, 0.35 s away and not frozen yet (0.2 s before)
    Walk w;
    w.swinging(1);
    WalkingMpcPlanner p = makeWalkingMpcPlanner(def);
    FootstepPlan live = w.plan;
    s.t = s.t_plan = 3.25;
    planWalkingMpc(p, w.plan, live, w.timeline, w.phase, s, std::nullopt);
    EXPECT_NEAR(p.input.x0_W(0, 0), 0.05, 1e-12);
    EXPECT_NEAR(p.input.x0_W(1, 0), 0.1, 1e-12);
    EXPECT_NEAR(p.input.x0_W(0, 1), 0.005, 1e-12);
    // frozen (0.1 s before touchdown), the next movable step is step 2, landing at 4.7 s
    s.t = s.t_plan = 3.5;
    planWalkingMpc(p, w.plan, live, w.timeline, w.phase, s, std::nullopt);
    EXPECT_EQ(p.frozen_step, 1);
    EXPECT_EQ(p.input.x0_W(0, 0), 0.04);
  }
}

// a solve's own state feedback (a recovery walk's) overrides the def's and its horizon
TEST(WalkingMpcPlanner, AStateFeedbackOfTheSolveOverridesTheDefs) {
  WalkingMpcPlannerDef def;
  def.state_feedback = 0.5;
  def.feedback_horizon = 0.6;
  WalkingMpcState s = restingAt(1.0, {0.04, 0.0});
  s.p_WCom = Eigen::Vector2d(0.06, 0.01);
  s.v_WCom = Eigen::Vector2d(0.2, 0.0);
  s.state_feedback = 1.0;
  Walk w;
  w.standing(0);  // the first step 1.5 s away: the def alone would ignore the measurement
  WalkingMpcPlanner p = makeWalkingMpcPlanner(def);
  FootstepPlan live = w.plan;
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, s, std::nullopt);
  EXPECT_EQ(p.input.x0_W(0, 0), 0.06);
  EXPECT_EQ(p.input.x0_W(1, 0), 0.2);
  EXPECT_EQ(p.input.x0_W(0, 1), 0.01);
  s.state_feedback = 0.25;
  planWalkingMpc(p, w.plan, live, w.timeline, w.phase, s, std::nullopt);
  EXPECT_NEAR(p.input.x0_W(0, 0), 0.045, 1e-12);
  EXPECT_NEAR(p.input.x0_W(1, 0), 0.05, 1e-12);
}

// the probe is the same period planned from the measured state: the walk's own plan and its
// steps stay those of the def's feedback, the probe equals a solve with state feedback 1
TEST(WalkingMpcPlanner, TheProbeIsThePeriodPlannedFromTheMeasuredState) {
  WalkingMpcPlannerDef def;
  def.state_feedback = 0.3;
  WalkingMpcState s = restingAt(3.25, {0.04, 0.08});
  s.p_WCom = Eigen::Vector2d(0.07, 0.09);  // pushed: 3 cm ahead, moving forward
  s.v_WCom = Eigen::Vector2d(0.4, 0.05);
  Walk w;
  w.swinging(1);
  WalkingMpcPlanner with_probe = makeWalkingMpcPlanner(def);
  WalkingMpcPlanner without = makeWalkingMpcPlanner(def);
  WalkingMpcPlanner measured = makeWalkingMpcPlanner(def);
  FootstepPlan live_a = w.plan, live_b = w.plan, live_c = w.plan;
  WalkingMpcState probed = s;
  probed.probe_measured = true;
  planWalkingMpc(with_probe, w.plan, live_a, w.timeline, w.phase, probed, std::nullopt);
  planWalkingMpc(without, w.plan, live_b, w.timeline, w.phase, s, std::nullopt);
  WalkingMpcState full = s;
  full.state_feedback = 1.0;
  planWalkingMpc(measured, w.plan, live_c, w.timeline, w.phase, full, std::nullopt);
  ASSERT_TRUE(with_probe.has_probe);
  EXPECT_FALSE(without.has_probe);
  ASSERT_EQ(with_probe.probe.status, FootstepMpcStatus::Optimal);
  // the walk is untouched by the probe
  EXPECT_EQ(with_probe.result.p_WCom, without.result.p_WCom);
  for (size_t k = 0; k < live_a.steps.size(); ++k) EXPECT_EQ(live_a.steps[k].target.p_W, live_b.steps[k].target.p_W);
  // the probe plans what the measured-state solve plans
  EXPECT_EQ(with_probe.probe_input.x0_W, measured.input.x0_W);
  EXPECT_LT((with_probe.probe.p_WCom - measured.result.p_WCom).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((with_probe.probe.slack_W - measured.result.slack_W).cwiseAbs().maxCoeff(), 1e-9);
  // and sees more of the push than the walk's own plan
  EXPECT_GT((with_probe.probe.p_WCom - without.result.p_WCom).cwiseAbs().maxCoeff(), 1e-3);
}

// N_D: the slack of the first samples fixed to zero; when the steps cannot hold the ZMP that
// long the solve is infeasible, and the planner solves again with the slack free
TEST(WalkingMpcPlanner, SlackFreeSamplesHoldTheSlackAtZeroOrFallBackWhenInfeasible) {
  Walk w;
  w.swinging(1);
  WalkingMpcState s = restingAt(3.25, {0.04, 0.08});
  s.state_feedback = 1.0;
  s.p_WCom = Eigen::Vector2d(0.04, 0.12);
  s.v_WCom = Eigen::Vector2d(0.0, 0.9);  // a hard push to the left, outwards of the stance
  WalkingMpcPlanner free = defaultPlanner();
  FootstepPlan live = w.plan;
  planWalkingMpc(free, w.plan, live, w.timeline, w.phase, s, std::nullopt);
  ASSERT_EQ(free.result.status, FootstepMpcStatus::Optimal);
  ASSERT_GT(free.result.max_slack, 1e-3);  // the case needs slack
  {
    // N_D = 3: no slack in the first three samples; still optimal
    WalkingMpcPlanner p = defaultPlanner();
    FootstepPlan l = w.plan;
    WalkingMpcState d = s;
    d.slack_free_samples = 3;
    planWalkingMpc(p, w.plan, l, w.timeline, w.phase, d, std::nullopt);
    EXPECT_EQ(p.slack_free_fallbacks, 0);
    ASSERT_EQ(p.result.status, FootstepMpcStatus::Optimal);
    EXPECT_EQ(p.input.fixed_slack_samples, 3);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p.result.slack_W.col(k).norm(), 0.0);
    EXPECT_GT(p.result.max_slack, 1e-3);  // the slack comes later, for the hand
  }
  {
    // N_D = N: nothing may leave the bounds, which the push makes infeasible; solved again free
    WalkingMpcPlanner p = defaultPlanner();
    FootstepPlan l = w.plan;
    WalkingMpcState d = s;
    d.slack_free_samples = p.mpc->def.samples;
    planWalkingMpc(p, w.plan, l, w.timeline, w.phase, d, std::nullopt);
    EXPECT_EQ(p.slack_free_fallbacks, 1);
    EXPECT_EQ(p.input.fixed_slack_samples, 0);
    ASSERT_EQ(p.result.status, FootstepMpcStatus::Optimal);
    EXPECT_LT((p.result.slack_W - free.result.slack_W).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(WalkingMpcPlanner, TheNominalVelocityIsTheWalksAdvance) {
  const SolePose2 start[2] = {{{0.0, 0.1}, 0.0}, {{0.0, -0.1}, 0.0}};
  GaitTiming timing;
  const FootstepPlan plan = walkStraight(start, 8, 0.1, 0.2, Side::Left, timing);
  const GaitTimeline timeline = makeGaitTimeline(plan);
  // in the middle of the walk every step moves the stance midpoint by 0.1 m in a 1.1 s cycle
  const Eigen::Vector2d v = nominalPlanVelocity(timeline, 3.0, 2.2);
  EXPECT_NEAR(v.x(), 0.1 / 1.1, 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
  const SolePose2 same[2] = {start[0], start[1]};
  const GaitTimeline in_place = makeGaitTimeline(walkInPlace(same, 4, Side::Left, timing));
  EXPECT_EQ(nominalPlanVelocity(in_place, 2.0, 1.6), Eigen::Vector2d::Zero());
}

TEST(WalkingMpcPlanner, BadDefsNameTheirField) {
  WalkingMpcPlannerDef def;
  def.freeze_before = -1.0;
  EXPECT_THROW(makeWalkingMpcPlanner(def), std::invalid_argument);
  def = WalkingMpcPlannerDef{};
  def.state_feedback = 1.5;
  try {
    makeWalkingMpcPlanner(def);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("state_feedback"), std::string::npos);
  }
}

}  // namespace
}  // namespace pushsim::control
