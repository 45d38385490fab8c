// The footstep MPC's support on both soles (standing, and the double supports before the first
// step and after the last), its pull of the steps towards reference positions, and reading a
// plan anywhere in its horizon.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "control/walking/footstep_mpc.hpp"
#include "control/walking/stance_box.hpp"

namespace pushsim::control {
namespace {

SolePose2 pose(double x, double y, double yaw = 0.0) { return SolePose2{{x, y}, yaw}; }

FootstepMpcInput standingInput(const FootstepMpc& mpc, double dcm_x) {
  FootstepMpcInput in = makeFootstepMpcInput(mpc);
  in.sole[index(Side::Left)] = pose(0.0, 0.1);
  in.sole[index(Side::Right)] = pose(0.0, -0.1);
  in.support.setConstant(kMpcBothSoles);
  // the CoM over the soles' midpoint, moving forward so that its DCM is at dcm_x
  in.x0_W.col(0) << 0.0, dcm_x * mpc.omega, 0.0;
  in.x0_W.col(1) << 0.0, 0.0, 0.0;
  return in;
}

// the box both soles give, written out for side-by-side soles at y = +-0.1: x is a sole's
// range scaled about its centre, y the segment between the soles' centres scaled about its
// middle (each foot keeps a share of the load)
struct Box {
  double x_lo, x_hi, y_lo, y_hi;
};
Box standingBox(const FootstepMpcDef& def, double scale) {
  const SoleRectangle& s = def.support;
  const double cx = 0.5 * (s.x_min + s.x_max), cy = 0.5 * (s.y_min + s.y_max);
  const double hx = 0.5 * scale * (s.x_max - s.x_min), hy = 0.5 * scale * (s.y_max - s.y_min);
  (void)hy;
  return {cx - hx, cx + hx, cy - scale * 0.1, cy + scale * 0.1};
}

TEST(FootstepMpcStanding, AtRestTheZmpStaysInsideTheBoxOfBothSoles) {
  const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  FootstepMpcInput in = standingInput(mpc, 0.0);
  in.x0_W.col(1) << 0.03, 0.0, 0.0;  // 3 cm towards the left sole, at rest
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  EXPECT_LT(r.max_slack, 1e-6);
  const Box b = standingBox(mpc.def, mpc.def.double_support_scale);
  for (int k = 0; k < mpc.def.samples; ++k) {
    EXPECT_GE(r.p_WZmp(0, k), b.x_lo - 1e-9);
    EXPECT_LE(r.p_WZmp(0, k), b.x_hi + 1e-9);
    EXPECT_GE(r.p_WZmp(1, k), b.y_lo - 1e-9);
    EXPECT_LE(r.p_WZmp(1, k), b.y_hi + 1e-9);
  }
  // the ZMP is drawn to the box's centre, midway between the soles: the CoM comes back
  EXPECT_LT(std::abs(r.p_WCom(1, mpc.def.samples - 1)), 0.03);
}

// the ankles hold a DCM well inside the ZMP box; beyond it the terminal capture (the DCM inside
// the whole soles' box at the end of the horizon) needs the slack: where a recovery step is due.
// (The threshold lies inside the box's edge: the cart-table's ZMP starts where the state puts it,
// here at the CoM, and the DCM runs off while the ZMP moves out in the first period.)
TEST(FootstepMpcStanding, SlackAppearsWhereTheDcmLeavesTheZmpBox) {
  FootstepMpcDef def = defaultFootstepMpcDef();
  def.double_support_scale = 0.8;
  const FootstepMpc mpc = makeFootstepMpc(def);
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  const Box b = standingBox(def, def.double_support_scale);
  FootstepMpcInput in = standingInput(mpc, 0.5 * (b.x_lo + b.x_hi) + 0.25 * (b.x_hi - b.x_lo));
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  EXPECT_LT(r.max_slack, 1e-3);
  in = standingInput(mpc, b.x_hi + 0.03);
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  EXPECT_GT(r.max_slack, 5e-3);
  // without slack it cannot be held at all: a status, not a throw
  in.fixed_slack_samples = mpc.def.samples;
  solveFootstepMpc(mpc, in, ws, r);
  EXPECT_EQ(r.status, FootstepMpcStatus::Infeasible);
}

TEST(FootstepMpcStanding, AStepWeightPullsTheStepToItsReference) {
  FootstepMpcDef def = defaultFootstepMpcDef();
  const FootstepMpc free_mpc = makeFootstepMpc(def);
  def.step_weight = 1e4;
  const FootstepMpc pulled_mpc = makeFootstepMpc(def);
  const Eigen::Vector2d ref(0.08, 0.06);
  double error[2];
  int m = 0;
  for (const FootstepMpc* mpc : {&free_mpc, &pulled_mpc}) {
    FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(*mpc);
    FootstepMpcResult r = makeFootstepMpcResult(*mpc);
    FootstepMpcInput in = makeFootstepMpcInput(*mpc);
    in.sole[index(Side::Left)] = pose(0.0, 0.1);
    in.sole[index(Side::Right)] = pose(0.0, -0.1);
    // at rest over the right sole's centre, the left foot in the air
    in.x0_W.col(0) << 0.04, 0.0, 0.0;
    in.x0_W.col(1) << -0.08, 0.0, 0.0;
    const std::array<double, 2> tt{0.6, 1.7};
    setWalkingSchedule(*mpc, Side::Right, tt, in);
    for (int j = 0; j < in.num_steps; ++j) {
      in.steps[static_cast<std::size_t>(j)].p_WRef = j == 0 ? ref : Eigen::Vector2d(0.10, -0.1);
    }
    solveFootstepMpc(*mpc, in, ws, r);
    ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
    EXPECT_LT(r.max_slack, 1e-3);
    error[m++] = (r.p_WStep.col(0) - ref).norm();
  }
  EXPECT_GT(error[0], 0.03);  // the free MPC does not go there by itself (v_ref = 0)...
  // ...the pulled one lands near it (the CoM has 0.6 s to get there: 1 cm short at 1e4)
  EXPECT_LT(error[1], 0.015);
  // a reference that is not finite is an input error when the weight reads it
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(pulled_mpc);
  FootstepMpcResult r = makeFootstepMpcResult(pulled_mpc);
  FootstepMpcInput in = makeFootstepMpcInput(pulled_mpc);
  const std::array<double, 1> tt{0.6};
  setWalkingSchedule(pulled_mpc, Side::Right, tt, in);
  in.steps[0].p_WRef.x() = std::nan("");
  solveFootstepMpc(pulled_mpc, in, ws, r);
  EXPECT_EQ(r.status, FootstepMpcStatus::InvalidInput);
  EXPECT_STREQ(r.invalid_field, "steps.p_WRef");
}

TEST(FootstepMpcStanding, ThePlanReadAnywhereMeetsItsSamples) {
  const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  FootstepMpcInput in = standingInput(mpc, 0.03);
  in.x0_W.col(1) << 0.02, -0.05, 0.1;
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  const double T = mpc.def.period;
  for (int i = 1; i <= mpc.def.samples; ++i) {
    // from either side of the sample instant
    for (const double tau : {i * T - 1e-12, i * T}) {
      const ComZmp2 s = footstepMpcPlanAt(mpc, r, tau);
      EXPECT_LT((s.p_WCom - r.p_WCom.col(i - 1)).norm(), 1e-9) << i;
      EXPECT_LT((s.v_WCom - r.v_WCom.col(i - 1)).norm(), 1e-9) << i;
      EXPECT_LT((s.p_WZmp - r.p_WZmp.col(i - 1)).norm(), 1e-9) << i;
    }
  }
  // inside the first period it is the first period's reference
  const ComZmp2 a = footstepMpcPlanAt(mpc, r, 0.037);
  const ComZmp2 b = footstepMpcReferenceAt(mpc, r, 0.037);
  EXPECT_LT((a.p_WCom - b.p_WCom).norm(), 1e-15);
  // past the horizon it holds its end
  const ComZmp2 end = footstepMpcPlanAt(mpc, r, 99.0);
  EXPECT_LT((end.p_WCom - r.p_WCom.col(mpc.def.samples - 1)).norm(), 1e-9);
}

TEST(StanceBox, SideBySideSolesGiveTheirHullInTheMidFrame) {
  const SolePose2 soles[2] = {pose(1.0, 0.1 + 2.0), pose(1.0, -0.1 + 2.0)};
  const SoleRectangle sole;  // x in [-0.07, 0.15], y in [-0.05, 0.05]
  const StanceBox b = stanceBox(soles, sole, 1.0);
  EXPECT_NEAR(b.x_lo, -0.07, 1e-12);
  EXPECT_NEAR(b.x_hi, 0.15, 1e-12);
  EXPECT_NEAR(b.y_lo, -0.15, 1e-12);
  EXPECT_NEAR(b.y_hi, 0.15, 1e-12);
  EXPECT_NEAR(b.y_centre[0], 0.1, 1e-12);
  EXPECT_NEAR(b.y_centre[1], -0.1, 1e-12);
  // scaled about its centre (x 0.04, y 0): 0.8 keeps 0.088 of the 0.11 half-length
  EXPECT_TRUE(insideStanceBox(b, {1.0 + 0.04 + 0.087, 2.0}, 0.8));
  EXPECT_FALSE(insideStanceBox(b, {1.0 + 0.04 + 0.089, 2.0}, 0.8));
  EXPECT_TRUE(insideStanceBox(b, {1.04, 2.0 - 0.119}, 0.8));
  EXPECT_FALSE(insideStanceBox(b, {1.04, 2.0 - 0.121}, 0.8));
  // turned by 90 degrees, the same box in the turned frame
  const SolePose2 turned[2] = {pose(-0.1, 0.0, M_PI / 2), pose(0.1, 0.0, M_PI / 2)};
  const StanceBox t = stanceBox(turned, sole, 1.0);
  EXPECT_NEAR(t.x_lo, -0.07, 1e-12);
  EXPECT_NEAR(t.y_hi, 0.15, 1e-12);
  EXPECT_TRUE(insideStanceBox(t, {0.0, 0.14}, 1.0));   // 0.14 ahead along the heading (+y)
  EXPECT_FALSE(insideStanceBox(t, {0.0, -0.08}, 1.0)); // 0.08 behind
  // staggered by more than a sole: the x range collapses to a point
  const SolePose2 staggered[2] = {pose(0.5, 0.1), pose(0.0, -0.1)};
  const StanceBox g = stanceBox(staggered, sole, 1.0);
  EXPECT_EQ(g.x_lo, g.x_hi);
}

TEST(FootstepMpcStanding, BadNewDefValuesThrowNamingTheField) {
  FootstepMpcDef def = defaultFootstepMpcDef();
  def.double_support_scale = 0.0;
  EXPECT_THROW(
      {
        try {
          makeFootstepMpc(def);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("double_support_scale"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  def = defaultFootstepMpcDef();
  def.step_weight = -1.0;
  EXPECT_THROW(makeFootstepMpc(def), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
