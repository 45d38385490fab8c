#include "control/walking/footstep_mpc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/control/qp/qp_test_support.hpp"
#include "tests/control/walking/footstep_mpc_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::MpcWalker;

const FootstepMpc& defaultMpc() {
  static const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  return mpc;
}

SolePose2 pose(double x, double y, double yaw = 0.0) { return SolePose2{{x, y}, yaw}; }

// a number for RecordProperty, in %g
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// --- the model ------------------------------------------------------------------------

// the condensed matrices are the discrete cart-table stepped sample by sample
TEST(FootstepMpc, PredictionsAreTheModelSteppedSampleBySample) {
  const FootstepMpc& mpc = defaultMpc();
  const int N = mpc.def.samples;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N01(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x0(N01(rng), N01(rng), N01(rng));
    Eigen::VectorXd U(N);
    for (int k = 0; k < N; ++k) U(k) = 10.0 * N01(rng);
    const Eigen::VectorXd C = mpc.Ps * x0 + mpc.Pu * U;
    const Eigen::VectorXd Cd = mpc.Pvs * x0 + mpc.Pvu * U;
    const Eigen::VectorXd Cdd = mpc.Pas * x0 + mpc.Pau * U;
    const Eigen::VectorXd Z = mpc.Pzs * x0 + mpc.Pzu * U;
    Eigen::Vector3d x = x0;
    for (int k = 0; k < N; ++k) {
      x = stepCartTable(mpc.model, x, U(k));
      EXPECT_NEAR(C(k), x(0), 1e-12) << k;
      EXPECT_NEAR(Cd(k), x(1), 1e-12) << k;
      EXPECT_NEAR(Cdd(k), x(2), 1e-12) << k;
      EXPECT_NEAR(Z(k), cartTableZmp(mpc.model, x), 1e-12) << k;
    }
  }
  // and the closed forms of CONTROL_NOTES sec. 5.2 entry by entry (i = 3, j = 1: n = 2)
  const double T = mpc.def.period, h = mpc.def.com_height / mpc.def.gravity;
  EXPECT_NEAR(mpc.Pu(2, 0), 19.0 * T * T * T / 6.0, 1e-16);
  EXPECT_NEAR(mpc.Pvu(2, 0), 5.0 * T * T / 2.0, 1e-16);
  EXPECT_NEAR(mpc.Pzu(2, 0), 19.0 * T * T * T / 6.0 - T * h, 1e-16);
  EXPECT_NEAR(mpc.Pzs(2, 2), 9.0 * T * T / 2.0 - h, 1e-16);
  EXPECT_EQ(mpc.Pu(0, 1), 0.0);  // causal
}

// the exact constant-jerk motion inside the first period, for the 1 kHz loop
TEST(FootstepMpc, FirstPeriodInterpolationIsTheExactCubic) {
  const FootstepMpc& mpc = defaultMpc();
  MpcWalker w(mpc, pose(0, 0.1), pose(0, -0.1), {0.0, -0.05}, 0.5);
  w.in.x0_W.col(0) << 0.01, 0.2, 0.3;
  w.in.x0_W.col(1) << -0.05, 0.1, -0.4;
  w.in.v_WComRef << 0.2, 0.0;
  w.prepare();
  w.solve();
  ASSERT_EQ(w.res.status, FootstepMpcStatus::Optimal);
  const double T = mpc.def.period;
  const ComZmp2 s0 = footstepMpcReferenceAt(mpc, w.res, 0.0);
  const ComZmp2 s1 = footstepMpcReferenceAt(mpc, w.res, T);
  for (int a = 0; a < 2; ++a) {
    EXPECT_EQ(s0.p_WCom(a), w.in.x0_W(0, a));
    EXPECT_EQ(s0.v_WCom(a), w.in.x0_W(1, a));
    EXPECT_EQ(s0.a_WCom(a), w.in.x0_W(2, a));
    EXPECT_NEAR(s1.p_WCom(a), w.res.p_WCom(a, 0), 1e-14);
    EXPECT_NEAR(s1.v_WCom(a), w.res.v_WCom(a, 0), 1e-14);
    EXPECT_NEAR(s1.a_WCom(a), w.res.a_WCom(a, 0), 1e-13);
    EXPECT_NEAR(s1.p_WZmp(a), w.res.p_WZmp(a, 0), 1e-14);
  }
  // velocity and acceleration are the derivatives of the position (central differences of
  // a cubic are exact up to rounding for the velocity's h^2 term: jerk h^2 / 6)
  const double dt = 1e-4;
  for (double tau : {0.013, 0.05, 0.087}) {
    const ComZmp2 m = footstepMpcReferenceAt(mpc, w.res, tau - dt);
    const ComZmp2 c = footstepMpcReferenceAt(mpc, w.res, tau);
    const ComZmp2 p = footstepMpcReferenceAt(mpc, w.res, tau + dt);
    for (int a = 0; a < 2; ++a) {
      EXPECT_NEAR((p.p_WCom(a) - m.p_WCom(a)) / (2 * dt), c.v_WCom(a),
                  std::abs(w.res.jerk0_W(a)) * dt * dt / 6.0 + 1e-9);
      EXPECT_NEAR((p.v_WCom(a) - m.v_WCom(a)) / (2 * dt), c.a_WCom(a), 1e-8);
      EXPECT_NEAR(c.p_WZmp(a),
                  c.p_WCom(a) - mpc.def.com_height / mpc.def.gravity * c.a_WCom(a), 1e-15);
    }
  }
  // clamped outside the period
  EXPECT_EQ(footstepMpcReferenceAt(mpc, w.res, -1.0).p_WCom, s0.p_WCom);
  EXPECT_EQ(footstepMpcReferenceAt(mpc, w.res, 5.0).p_WCom, s1.p_WCom);
}

// --- the schedule ---------------------------------------------------------------------

TEST(FootstepMpc, WalkingScheduleAssignsSamplesFromTheirTransfer) {
  const FootstepMpc& mpc = defaultMpc();  // N = 16, T = 0.1 s, M = 2
  FootstepMpcInput in = makeFootstepMpcInput(mpc);
  // on the right foot until 0.3 s, then step 0 (left) until 1.4 s, then step 1 (right);
  // a third transfer at 2.5 s is beyond the 1.6 s horizon
  const std::array<double, 3> tt{0.3, 1.4, 2.5};
  setWalkingSchedule(mpc, Side::Right, tt, in);
  ASSERT_EQ(in.num_steps, 2);
  for (int k = 0; k < 16; ++k) {
    const int i = k + 1;  // sample i at iT; on a transfer instant it belongs to the new foot
    const int expected = i < 3 ? kMpcRightSole : i < 14 ? 0 : 1;
    EXPECT_EQ(in.support(k), expected) << "sample " << i;
  }
  EXPECT_EQ(in.steps[0].side, Side::Left);
  EXPECT_EQ(in.steps[0].reach_from, kMpcRightSole);
  EXPECT_EQ(in.steps[1].side, Side::Right);
  EXPECT_EQ(in.steps[1].reach_from, 0);
  // only room for max_steps: a schedule of three transfers in the horizon keeps two
  const std::array<double, 3> tight{0.1, 0.5, 0.9};
  setWalkingSchedule(mpc, Side::Left, tight, in);
  EXPECT_EQ(in.num_steps, 2);
  EXPECT_EQ(in.support(15), 1);
  EXPECT_EQ(in.steps[0].reach_from, kMpcLeftSole);
}

// --- optimality and constraints on random states ----------------------------------------

// a random walking state: stance foot and yaws, CoM near it with up to 0.6 m/s, a wall on
// the left with room for the steps, random transfer times and N_D
FootstepMpcInput randomInput(const FootstepMpc& mpc, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  FootstepMpcInput in = makeFootstepMpcInput(mpc);
  const Side stance = U01(rng) < 0.5 ? Side::Left : Side::Right;
  const double s = stance == Side::Left ? 1.0 : -1.0;
  const double yaw = 0.3 * U(rng);
  in.sole[index(stance)] = pose(0.2 * U(rng), s * 0.1 + 0.05 * U(rng), yaw);
  in.sole[index(otherSide(stance))] = pose(0.0, -s * 0.1, 0.0);  // swinging, not used
  const Eigen::Vector2d p_st = in.sole[index(stance)].p_W;
  in.x0_W.col(0) << p_st.x() + 0.05 * U(rng), 0.6 * U(rng), 0.5 * U(rng);
  in.x0_W.col(1) << p_st.y() - s * 0.06 + 0.03 * U(rng), 0.3 * U(rng), 0.5 * U(rng);
  in.v_WComRef << 0.3 * U(rng), 0.1 * U(rng);
  const double t0 = 0.1 + 1.0 * U01(rng);
  const std::array<double, 3> tt{t0, t0 + 1.1, t0 + 2.2};
  setWalkingSchedule(mpc, stance, tt, in);
  for (int j = 0; j < in.num_steps; ++j) {
    in.steps[static_cast<std::size_t>(j)].yaw = yaw + 0.2 * U(rng);
  }
  if (U01(rng) < 0.7) {
    // the wall's face 0.6 .. 1.0 m to the left of the stance foot, facing -y (slightly turned)
    WallLine wall;
    const double turn = 0.1 * U(rng);
    wall.n_W = Eigen::Vector2d(std::sin(turn), -std::cos(turn));
    wall.p_W = p_st + Eigen::Vector2d(0.0, 0.6 + 0.4 * U01(rng));
    in.wall = wall;
  }
  in.fixed_slack_samples = static_cast<int>(U01(rng) * 6.0);
  return in;
}

// the rotated support rectangle of a sample's foot, ZMP + slack inside it
double zmpViolation(const FootstepMpc& mpc, const FootstepMpcInput& in,
                    const FootstepMpcResult& r, int k) {
  const int s = in.support(k);
  SolePose2 foot;
  if (s < 0) {
    foot = in.sole[s == kMpcLeftSole ? 0 : 1];
  } else {
    foot = SolePose2{r.p_WStep.col(s), in.steps[static_cast<std::size_t>(s)].yaw};
  }
  const Eigen::Vector2d p_S = foot.toSole(r.p_WZmp.col(k) + r.slack_W.col(k));
  const Eigen::Vector2d lo = mpc.support_center_S - mpc.support_half_S;
  const Eigen::Vector2d hi = mpc.support_center_S + mpc.support_half_S;
  return std::max({lo.x() - p_S.x(), p_S.x() - hi.x(), lo.y() - p_S.y(), p_S.y() - hi.y()});
}

// the reach polygon and the wall, checked as footstep_checks does: in the previous foot's frame
void expectStepsAllowed(const FootstepMpc& mpc, const FootstepMpcInput& in,
                        const FootstepMpcResult& r, double tol) {
  for (int j = 0; j < in.num_steps; ++j) {
    if (j == 0 && in.frozen_first_step_p_W) continue;
    const FootstepMpcStep& st = in.steps[static_cast<std::size_t>(j)];
    SolePose2 prev;
    if (st.reach_from < 0) {
      prev = in.sole[st.reach_from == kMpcLeftSole ? 0 : 1];
    } else {
      prev = SolePose2{r.p_WStep.col(st.reach_from),
                       in.steps[static_cast<std::size_t>(st.reach_from)].yaw};
    }
    const Eigen::Vector2d p_S = prev.toSole(r.p_WStep.col(j));
    const double width = (st.side == Side::Left ? 1.0 : -1.0) * p_S.y();
    EXPECT_LE(p_S.x(), mpc.def.reach.forward + tol) << j;
    EXPECT_LE(-p_S.x(), mpc.def.reach.backward + tol) << j;
    EXPECT_GE(width, mpc.def.reach.width_min - tol) << j;
    EXPECT_LE(width, mpc.def.reach.width_max + tol) << j;
    if (in.wall) {
      EXPECT_GE(wallDistance(*in.wall, r.p_WStep.col(j)), mpc.def.wall_clearance - tol) << j;
    }
  }
}

// the DCM at sample N inside the capture box of the last support (see the header)
double captureViolation(const FootstepMpc& mpc, const FootstepMpcInput& in,
                        const FootstepMpcResult& r) {
  const int N = mpc.def.samples;
  const int last = in.support(N - 1);
  SolePose2 foot;
  Side side;
  if (last < 0) {
    foot = in.sole[last == kMpcLeftSole ? 0 : 1];
    side = last == kMpcLeftSole ? Side::Left : Side::Right;
  } else {
    foot = SolePose2{r.p_WStep.col(last), in.steps[static_cast<std::size_t>(last)].yaw};
    side = in.steps[static_cast<std::size_t>(last)].side;
  }
  const Eigen::Vector2d xi = r.p_WCom.col(N - 1) + r.v_WCom.col(N - 1) / mpc.omega;
  const Eigen::Vector2d p_S = foot.toSole(xi);
  const StepReachDef& reach = mpc.def.reach;
  const bool next_left = side == Side::Right;
  const double y_lo = next_left ? mpc.def.support.y_min : -reach.width_max;
  const double y_hi = next_left ? reach.width_max : mpc.def.support.y_max;
  double v = std::max({-reach.backward - p_S.x(), p_S.x() - reach.forward, y_lo - p_S.y(),
                       p_S.y() - y_hi});
  if (in.wall) v = std::max(v, mpc.def.wall_clearance - wallDistance(*in.wall, xi));
  return v;
}

// the whole scene turned by yaw about the world origin
FootstepMpcInput rotated(const FootstepMpcInput& in, double yaw) {
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  FootstepMpcInput out = in;
  out.x0_W = in.x0_W * R.transpose();
  out.v_WComRef = R * in.v_WComRef;
  for (int s = 0; s < 2; ++s) out.sole[s] = SolePose2{R * in.sole[s].p_W, in.sole[s].yaw + yaw};
  for (auto& st : out.steps) st.yaw += yaw;
  if (in.wall) out.wall = WallLine{R * in.wall->p_W, R * in.wall->n_W};
  if (in.frozen_first_step_p_W) out.frozen_first_step_p_W = R * *in.frozen_first_step_p_W;
  return out;
}

// Random states of two kinds. Half are states of a walk beside a wall, turned by a random
// yaw, with the CoM velocity perturbed by up to 0.02 m/s per axis, turning steps (+-0.2 rad)
// and a random N_D: mostly no slack is needed. The other half are violent (randomInput):
// mostly the steps cannot capture them and slack is needed. Every one must be a KKT point of
// its QP and satisfy every constraint in its own terms.
TEST(FootstepMpc, RandomStatesSatisfyKktAndEveryConstraint) {
  const FootstepMpc& mpc = defaultMpc();
  std::vector<FootstepMpcInput> walk_states;
  {
    MpcWalker w(mpc, pose(0, 0.1), pose(0, -0.1), {0.0, 0.0}, 0.5);
    w.in.v_WComRef << 0.15, 0.0;
    w.in.wall = WallLine{{0.0, 0.55}, {0.0, -1.0}};
    w.freeze_before = 0.2;
    for (int k = 0; k < 120; ++k) {
      w.prepare();
      if (k >= 20) walk_states.push_back(w.in);
      w.solve();
      w.advance();
    }
    ASSERT_EQ(w.failures, 0);
  }
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int with_slack = 0, without_slack = 0;
  double worst_stationarity = 0.0, worst_complementarity = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    FootstepMpcInput in;
    if (trial % 2 == 0) {
      in = walk_states[static_cast<std::size_t>(trial / 2) % walk_states.size()];
      in.x0_W(1, 0) += 0.02 * U(rng);
      in.x0_W(1, 1) += 0.02 * U(rng);
      in.fixed_slack_samples = static_cast<int>(3.0 * (1.0 + U(rng)));
      // every other one as walked, along x beside a wall along x: no row mixes the axes and
      // the QP is solved as two axis QPs; the rest turned and with turning steps
      if (trial % 4 == 2) {
        for (auto& st : in.steps) st.yaw += 0.2 * U(rng);
        in = rotated(in, M_PI * U(rng));
      }
    } else {
      in = randomInput(mpc, rng);
    }
    in.warm_start = trial % 3 != 0;
    solveFootstepMpc(mpc, in, ws, r);
    ASSERT_EQ(r.status, FootstepMpcStatus::Optimal) << trial;
    EXPECT_EQ(r.separated, trial % 4 == 0) << trial;
    // KKT of the QP that was solved, with its multipliers; complementarity relative to the
    // multipliers, which reach w_S |S| ~ 1e5 on rows whose slack is rounding
    // the stationarity residual relative to the size of its terms: H x + g = C' y
    const testing::KktResiduals k = testing::kktResiduals(ws.qp, ws.qp_result);
    const double y_max = 1.0 + ws.qp_result.y_in.lpNorm<Eigen::Infinity>();
    const double scale = 1.0 + ws.qp.g.lpNorm<Eigen::Infinity>() +
                         ws.qp.H.lpNorm<Eigen::Infinity>() *
                             ws.qp_result.x.lpNorm<Eigen::Infinity>() +
                         ws.qp.C_in.lpNorm<Eigen::Infinity>() * y_max;
    EXPECT_LE(k.stationarity, 1e-12 * scale) << trial;
    EXPECT_LE(k.primal, 1e-9) << trial;
    EXPECT_LE(k.dual, 1e-12) << trial;
    EXPECT_LE(k.complementarity, 1e-12 * y_max) << trial;
    worst_stationarity = std::max(worst_stationarity, k.stationarity / scale);
    worst_complementarity = std::max(worst_complementarity, k.complementarity / y_max);
    // and the constraints in their own terms
    for (int s = 0; s < mpc.def.samples; ++s) EXPECT_LE(zmpViolation(mpc, in, r, s), 1e-9) << trial;
    expectStepsAllowed(mpc, in, r, 1e-9);
    EXPECT_LE(captureViolation(mpc, in, r), 1e-9) << trial;
    for (int s = 0; s < in.fixed_slack_samples; ++s) {
      EXPECT_EQ(r.slack_W(0, s), 0.0);
      EXPECT_EQ(r.slack_W(1, s), 0.0);
    }
    // the reported trajectories are the model driven by the reported jerks
    for (int a = 0; a < 2; ++a) {
      Eigen::Vector3d x = in.x0_W.col(a);
      for (int s = 0; s < mpc.def.samples; ++s) {
        x = stepCartTable(mpc.model, x, r.jerk_W(a, s));
        EXPECT_NEAR(r.p_WCom(a, s), x(0), 1e-12);
        EXPECT_NEAR(r.v_WCom(a, s), x(1), 1e-12);
        EXPECT_NEAR(r.p_WZmp(a, s), cartTableZmp(mpc.model, x), 1e-12);
      }
    }
    if (r.max_slack > 1e-3) ++with_slack;
    if (r.max_slack < 1e-5) ++without_slack;
  }
  // the random states span both regimes
  EXPECT_GT(with_slack, 50);
  EXPECT_GT(without_slack, 50);
  RecordProperty("worst_relative_stationarity", num(worst_stationarity));
  RecordProperty("worst_relative_complementarity", num(worst_complementarity));
}

// the two axis QPs give the whole QP's optimum: the same point and cost as solving the whole
// 68-variable QP in one, and multipliers that satisfy its KKT conditions
TEST(FootstepMpc, AxisQpsSolveTheWholeQp) {
  const FootstepMpc& mpc = defaultMpc();
  MpcWalker w(mpc, pose(0, 0.1), pose(0, -0.1), {0.0, 0.0}, 0.5);
  w.in.v_WComRef << 0.2, 0.0;
  w.in.wall = WallLine{{0.0, 0.5}, {0.0, -1.0}};
  QpWorkspace qws = makeQpWorkspace(dimsOf(w.ws.qp));
  QpResult whole = makeQpResult(dimsOf(w.ws.qp));
  int separated = 0;
  for (int k = 0; k < 60; ++k) {
    w.prepare();
    if (k % 20 == 10) w.in.x0_W(1, 1) += 0.3;  // and some with slack
    w.solve();
    ASSERT_EQ(w.res.status, FootstepMpcStatus::Optimal) << k;
    separated += w.res.separated;
    solveQp(w.ws.qp, mpc.def.qp, qws, whole);
    ASSERT_EQ(whole.status, QpStatus::Optimal) << k;
    const QpResult& parts = w.ws.qp_result;
    EXPECT_LT((parts.x - whole.x).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + whole.x.cwiseAbs().maxCoeff()))
        << k;
    EXPECT_NEAR(parts.objective, whole.objective, 1e-9 * (1.0 + std::abs(whole.objective))) << k;
    // the multipliers need not be equal (degenerate active rows, e.g. a capture row and a
    // ZMP row of the last sample, share the load in any proportion), but they must be
    // multipliers of the whole QP
    const testing::KktResiduals kkt = testing::kktResiduals(w.ws.qp, parts);
    const double scale = 1.0 + w.ws.qp.g.lpNorm<Eigen::Infinity>() +
                         w.ws.qp.H.lpNorm<Eigen::Infinity>();
    EXPECT_LE(kkt.stationarity, 1e-9 * scale) << k;
    EXPECT_LE(kkt.primal, 1e-9) << k;
    EXPECT_LE(kkt.dual, 1e-12) << k;
    EXPECT_LE(kkt.complementarity, 1e-12 * (1.0 + parts.y_in.lpNorm<Eigen::Infinity>())) << k;
    w.advance();
  }
  EXPECT_EQ(separated, 60);
}

// The problem is rotation invariant: the walk along a heading of 0.7 rad beside a wall along
// it, pushed once, is the walk along x turned (to rounding), and it is solved in the heading's
// frame as two axis QPs. With splayed feet (left +0.1 rad, right -0.1 rad) the yaws differ and
// the whole QP is solved, turned or not alike.
TEST(FootstepMpc, AWalkAlongAHeadingIsTheWalkAlongXTurned) {
  const FootstepMpc& mpc = defaultMpc();
  for (double splay : {0.0, 0.1}) {
    const double heading = 0.7;
    const Eigen::Rotation2Dd R(heading);
    MpcWalker a(mpc, pose(0, 0.1, splay), pose(0, -0.1, -splay), {0.0, 0.0}, 0.5);
    MpcWalker b(mpc, SolePose2{R * Eigen::Vector2d(0, 0.1), heading + splay},
                SolePose2{R * Eigen::Vector2d(0, -0.1), heading - splay}, {0.0, 0.0}, 0.5);
    a.splay = b.splay = splay;
    b.heading = heading;
    a.freeze_before = b.freeze_before = 0.2;
    a.in.v_WComRef << 0.2, 0.05;
    b.in.v_WComRef = R * a.in.v_WComRef;
    a.in.wall = WallLine{{0.0, 0.6}, {0.0, -1.0}};
    b.in.wall = WallLine{R * a.in.wall->p_W, R * a.in.wall->n_W};
    for (int k = 0; k < 60; ++k) {
      a.prepare();
      b.prepare();
      if (k == 25) {
        a.in.x0_W(1, 1) += 0.3;
        b.in.x0_W.row(1) += (R * Eigen::Vector2d(0.0, 0.3)).transpose();
      }
      a.solve();
      b.solve();
      ASSERT_EQ(a.res.status, FootstepMpcStatus::Optimal) << k;
      ASSERT_EQ(b.res.status, FootstepMpcStatus::Optimal) << k;
      EXPECT_EQ(a.res.separated, splay == 0.0);
      EXPECT_EQ(b.res.separated, splay == 0.0);
      for (int j = 0; j < a.in.num_steps; ++j) {
        EXPECT_LT((R * a.res.p_WStep.col(j) - b.res.p_WStep.col(j)).norm(), 1e-9) << k;
      }
      for (int i = 0; i < mpc.def.samples; ++i) {
        EXPECT_LT((R * a.res.p_WCom.col(i) - b.res.p_WCom.col(i)).norm(), 1e-9) << k;
        EXPECT_LT((R * a.res.p_WZmp.col(i) - b.res.p_WZmp.col(i)).norm(), 1e-9) << k;
        EXPECT_LT((R * a.res.slack_W.col(i) - b.res.slack_W.col(i)).norm(), 1e-9) << k;
      }
      EXPECT_NEAR(a.res.max_slack, b.res.max_slack, 1e-9);
      // and in its own terms, in the world
      expectStepsAllowed(mpc, b.in, b.res, 1e-9);
      for (int i = 0; i < mpc.def.samples; ++i) EXPECT_LE(zmpViolation(mpc, b.in, b.res, i), 1e-9);
      EXPECT_LE(captureViolation(mpc, b.in, b.res), 1e-9);
      if (b.in.frozen_first_step_p_W) {
        EXPECT_EQ(b.res.p_WStep.col(0), *b.in.frozen_first_step_p_W);
      }
      a.advance();
      b.advance();
    }
    EXPECT_GE(b.touchdowns, 4);
  }
}

// the optimum is the minimum: no feasible perturbation of it lowers the cost
TEST(FootstepMpc, NoFeasibleNeighbourIsCheaper) {
  const FootstepMpc& mpc = defaultMpc();
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> N01(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const FootstepMpcInput in = randomInput(mpc, rng);
    solveFootstepMpc(mpc, in, ws, r);
    ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
    const QpProblem& p = ws.qp;
    const Eigen::VectorXd x = ws.qp_result.x;
    const double f0 = 0.5 * x.dot(p.H * x) + p.g.dot(x);
    for (int k = 0; k < 200; ++k) {
      Eigen::VectorXd dx(x.size());
      for (int i = 0; i < dx.size(); ++i) dx(i) = 1e-4 * N01(rng);
      const Eigen::VectorXd y = x + dx;
      if (((p.C_in * y - p.d_in).array() < 0.0).any()) continue;
      EXPECT_GE(0.5 * y.dot(p.H * y) + p.g.dot(y), f0 - 1e-12 * (1.0 + std::abs(f0)));
    }
  }
}

// --- walking ---------------------------------------------------------------------------

// Walks on the model from rest at a constant reference velocity and returns the steady state.
struct SteadyWalk {
  double v_exec = 0.0;            // mean CoM velocity over the last 10 steps [m/s]
  double step_min = 0.0, step_max = 0.0;  // forward advance of the last 10 steps [m]
  double horizon_mean_min = 0.0, horizon_mean_max = 0.0;  // of v_x over each horizon [m/s]
  double horizon_mean_y = 0.0;    // largest |mean v_y| over a horizon [m/s]
  double width = 0.0;             // lateral distance of the feet at the end [m]
  double max_slack = 0.0;         // over the last half [m]
};

SteadyWalk walkSteadily(const FootstepMpc& mpc, double v_ref) {
  MpcWalker w(mpc, pose(0, 0.1), pose(0, -0.1), {0.0, 0.0}, 0.5);
  w.in.v_WComRef << v_ref, 0.0;
  const int ticks = 300;  // 30 s, 27 steps
  std::vector<double> x_com, transfer_x;
  SteadyWalk out;
  out.horizon_mean_min = 1e9;
  out.horizon_mean_max = -1e9;
  for (int k = 0; k < ticks; ++k) {
    const int before = w.touchdowns;
    w.tick();
    EXPECT_EQ(w.res.status, FootstepMpcStatus::Optimal) << k;
    if (w.touchdowns > before) transfer_x.push_back(w.in.sole[index(w.stance)].p_W.x());
    if (k >= ticks / 2) {
      const double m = w.res.v_WCom.row(0).mean();
      out.horizon_mean_min = std::min(out.horizon_mean_min, m);
      out.horizon_mean_max = std::max(out.horizon_mean_max, m);
      out.horizon_mean_y = std::max(out.horizon_mean_y, std::abs(w.res.v_WCom.row(1).mean()));
      out.max_slack = std::max(out.max_slack, w.res.max_slack);
    }
    x_com.push_back(w.in.x0_W(0, 0));
  }
  const int span = 10 * 11;  // 10 whole steps of 11 samples
  out.v_exec = (x_com[ticks - 1] - x_com[ticks - 1 - span]) / (span * mpc.def.period);
  out.step_min = 1e9;
  out.step_max = -1e9;
  for (std::size_t s = transfer_x.size() - 10; s < transfer_x.size(); ++s) {
    out.step_min = std::min(out.step_min, transfer_x[s] - transfer_x[s - 1]);
    out.step_max = std::max(out.step_max, transfer_x[s] - transfer_x[s - 1]);
  }
  out.width = std::abs(w.in.sole[0].p_W.y() - w.in.sole[1].p_W.y());
  return out;
}

// A constant velocity reference, from rest: in steady state the CoM walks at a derived
// fraction of it and the steps advance by the same amount each.
//
// The executed velocity. The conservative rectangle is 2.2 cm x 1 cm, so the ZMP is nearly
// pinned to each foot's centre for the Ts = 1.1 s that foot carries the weight. The periodic
// LIPM gait of mean velocity v then has, at tau in [-Ts/2, Ts/2] from the middle of a step,
// the velocity v phi(tau) with phi = a cosh(w tau) / sinh(a), a = w Ts / 2 = 1.950,
// w = sqrt(g / z_c) = 3.546 1/s, and mean(phi) = 1. The cost alpha sum_i (v_i - v_ref)^2 over
// samples that sweep all phases is least over the gait's scale at
//     v = v_ref mean(phi) / mean(phi^2),  mean(phi^2) = (a^2 / sinh^2 a)(1 + sinh(2a) / 2a) / 2
//       = 1.1758,   so v = 0.850 v_ref,
// below v_ref because the cost weighs the fast ends of each step more than the slow middle.
// The ZMP's freedom inside the rectangle can only flatten phi, towards v_ref: the bound is
// 0.850 v_ref (less 1 % for the sampling) <= v_exec <= v_ref.
//
// The horizon's mean. c(t) = v t + p(t) with p periodic; over H = N T = 1.6 s the mean of the
// predicted velocity is v + (p(H) - p(0)) / H, and for the pinned gait
// p = (L/2) sinh(w tau) / sinh(a) - L tau / Ts has max p - min p = 0.178 L (extremes at
// cosh(w tau) = 2 sinh(a) / (w Ts)), L = v Ts: within 0.178 Ts / H = 12.2 % of v.
// Sideways the ZMP alternates between the feet W apart; the periodic sway
// c = (W/2)(1 - cosh(w tau) / cosh(a)) spans 0.72 W, so |mean v_y| <= 0.72 W / H.
TEST(FootstepMpc, ConstantVelocityReferenceIsReachedWhileStepping) {
  const FootstepMpc& mpc = defaultMpc();
  const double a = mpc.omega * 1.1 / 2.0;
  const double mean_phi2 =
      (a * a / (std::sinh(a) * std::sinh(a))) * (1.0 + std::sinh(2 * a) / (2 * a)) / 2.0;
  EXPECT_NEAR(mean_phi2, 1.1758, 1e-4);
  for (double v_ref : {0.1, 0.2, 0.3}) {
    const SteadyWalk s = walkSteadily(mpc, v_ref);
    EXPECT_GE(s.v_exec, 0.99 * v_ref / mean_phi2) << v_ref;
    EXPECT_LE(s.v_exec, v_ref) << v_ref;
    // the steps advance, each by what the CoM covers in a step (a periodic gait)
    EXPECT_NEAR(s.step_min, s.v_exec * 1.1, 2e-3) << v_ref;
    EXPECT_NEAR(s.step_max, s.v_exec * 1.1, 2e-3) << v_ref;
    EXPECT_GE(s.horizon_mean_min, (1.0 - 0.122) * s.v_exec) << v_ref;
    EXPECT_LE(s.horizon_mean_max, (1.0 + 0.122) * s.v_exec) << v_ref;
    EXPECT_LE(s.horizon_mean_y, 0.72 * s.width / 1.6) << v_ref;
    // steady walking needs no slack (what there is, is the penalty's S = lambda / w_S)
    EXPECT_LT(s.max_slack, 1e-5) << v_ref;
    RecordProperty("v_exec_over_v_ref_" + num(v_ref), num(s.v_exec / v_ref));
    RecordProperty("steady_max_slack_" + num(v_ref), num(s.max_slack));
  }
}

// With the whole sole as the bound (support_scale 1) and little ZMP centring, the ZMP can run
// under the CoM (z = c makes cdd = 0): the velocity can be the reference at every instant as
// long as a step is no longer than the 0.22 m sole, and it is.
TEST(FootstepMpc, WithTheWholeSoleTheReferenceIsTrackedExactly) {
  FootstepMpcDef def = defaultFootstepMpcDef();
  def.support_scale = 1.0;
  def.zmp_weight = 1e-3;
  const FootstepMpc mpc = makeFootstepMpc(def);
  const SteadyWalk s = walkSteadily(mpc, 0.15);
  EXPECT_NEAR(s.v_exec, 0.15, 0.01 * 0.15);
  EXPECT_NEAR(s.horizon_mean_min, 0.15, 0.01 * 0.15);
  EXPECT_NEAR(s.horizon_mean_max, 0.15, 0.01 * 0.15);
  EXPECT_NEAR(s.step_min, 0.15 * 1.1, 2e-3);
}

// walking beside the wall: no step ever comes closer than the clearance or leaves the reach
TEST(FootstepMpc, WalkingBesideAWallKeepsClearanceAndReach) {
  const FootstepMpc& mpc = defaultMpc();
  MpcWalker w(mpc, pose(0, 0.1), pose(0, -0.1), {0.0, 0.0}, 0.5);
  WallLine wall;
  wall.p_W = {0.0, 0.5};
  wall.n_W = {0.0, -1.0};
  w.in.wall = wall;
  // a reference towards the wall, which the steps cannot follow past the clearance
  w.in.v_WComRef << 0.1, 0.15;
  for (int k = 0; k < 150; ++k) {
    w.prepare();
    w.solve();
    ASSERT_EQ(w.res.status, FootstepMpcStatus::Optimal) << k;
    expectStepsAllowed(mpc, w.in, w.res, 1e-9);
    w.advance();
  }
  EXPECT_GE(wallDistance(wall, w.in.sole[0].p_W), mpc.def.wall_clearance - 1e-9);
  EXPECT_GE(wallDistance(wall, w.in.sole[1].p_W), mpc.def.wall_clearance - 1e-9);
}

// --- slack ----------------------------------------------------------------------------

// a lateral push: 1.5 m/s to the left with the weight on the left foot. The capture point is
// v / w = 0.42 m beyond the CoM, while a right-stance step can land at most width_max = 0.45 m
// from the stance foot, after the 0.3 s the left foot still carries the weight: no footstep
// captures it, the ZMP must leave the conservative rectangle.
FootstepMpcInput pushedInput(const FootstepMpc& mpc) {
  FootstepMpcInput in = makeFootstepMpcInput(mpc);
  in.sole[index(Side::Left)] = pose(0.0, 0.1);
  in.sole[index(Side::Right)] = pose(0.0, -0.1);
  in.x0_W.col(0) << 0.04, 0.0, 0.0;
  in.x0_W.col(1) << 0.1, 1.5, 0.0;
  const std::array<double, 3> tt{0.3, 1.4, 2.5};
  setWalkingSchedule(mpc, Side::Left, tt, in);
  return in;
}

TEST(FootstepMpc, AnUncapturableVelocityNeedsSlack) {
  const FootstepMpc& mpc = defaultMpc();
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  FootstepMpcInput in = pushedInput(mpc);
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  EXPECT_GT(r.max_slack, 0.01);  // centimetres, not the penalty's rounding
  RecordProperty("pushed_max_slack", num(r.max_slack));
  // the steps are at their reach: the right foot as far right as... it is a left push, so
  // the second (left) step is pushed to its widest from the first
  expectStepsAllowed(mpc, in, r, 1e-9);
  // the first N_D slacks are exactly zero, the rest carry the shift
  in.fixed_slack_samples = 6;
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(r.slack_W(0, k), 0.0);
    EXPECT_EQ(r.slack_W(1, k), 0.0);
    // the QP's own variables: decoupled, they stay at (rounding of) zero
    EXPECT_LT(std::abs(ws.qp_result.x(mpcSlackIndex(mpc, 0, k))), 1e-12);
    EXPECT_LT(std::abs(ws.qp_result.x(mpcSlackIndex(mpc, 1, k))), 1e-12);
  }
  EXPECT_GT(r.max_slack, 0.01);
  for (int k = 0; k < mpc.def.samples; ++k) EXPECT_LE(zmpViolation(mpc, in, r, k), 1e-9);
  // with no slack allowed at all, the bounds cannot hold: a status, no throw
  in.fixed_slack_samples = mpc.def.samples;
  EXPECT_NO_THROW(solveFootstepMpc(mpc, in, ws, r));
  EXPECT_EQ(r.status, FootstepMpcStatus::Infeasible);
  EXPECT_EQ(r.qp_status, QpStatus::Infeasible);
  // and the next solve starts cold and succeeds again
  in.fixed_slack_samples = 0;
  solveFootstepMpc(mpc, in, ws, r);
  EXPECT_EQ(r.status, FootstepMpcStatus::Optimal);
}

// a huge slack weight makes the bounds nearly hard: the scaled slack keeps the Hessian at the
// identity in that block, so the solve still succeeds, with the least slack that is needed
TEST(FootstepMpc, AHugeSlackWeightStillSolvesWithTheLeastSlack) {
  FootstepMpcDef def = defaultFootstepMpcDef();
  const FootstepMpc normal = makeFootstepMpc(def);
  def.slack_weight = 1e12;
  const FootstepMpc hard = makeFootstepMpc(def);
  FootstepMpcResult r_normal = makeFootstepMpcResult(normal);
  FootstepMpcResult r_hard = makeFootstepMpcResult(hard);
  FootstepMpcWorkspace ws_normal = makeFootstepMpcWorkspace(normal);
  FootstepMpcWorkspace ws_hard = makeFootstepMpcWorkspace(hard);
  const FootstepMpcInput in = pushedInput(normal);
  solveFootstepMpc(normal, in, ws_normal, r_normal);
  EXPECT_NO_THROW(solveFootstepMpc(hard, in, ws_hard, r_hard));
  ASSERT_EQ(r_hard.status, FootstepMpcStatus::Optimal) << toString(r_hard.status);
  EXPECT_GT(r_hard.max_slack, 0.005);
  RecordProperty("max_slack_w1e6", num(r_normal.max_slack));
  RecordProperty("max_slack_w1e12", num(r_hard.max_slack));
  // sum |S|^2 is what the hard weight minimizes first
  EXPECT_LE(r_hard.slack_W.squaredNorm(), r_normal.slack_W.squaredNorm() * (1.0 + 1e-6));
  for (int k = 0; k < hard.def.samples; ++k) EXPECT_LE(zmpViolation(hard, in, r_hard, k), 1e-7);
}

// --- frozen step ------------------------------------------------------------------------

TEST(FootstepMpc, AFrozenStepStaysWhereItWasPut) {
  const FootstepMpc& mpc = defaultMpc();
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  FootstepMpcInput in = makeFootstepMpcInput(mpc);
  in.sole[index(Side::Left)] = pose(0.0, 0.1);
  in.sole[index(Side::Right)] = pose(0.0, -0.1);
  in.x0_W.col(0) << 0.02, 0.2, 0.0;
  in.x0_W.col(1) << 0.06, -0.15, -0.5;
  in.v_WComRef << 0.2, 0.0;
  const std::array<double, 2> tt{0.2, 1.3};
  setWalkingSchedule(mpc, Side::Left, tt, in);
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  const Eigen::Vector2d free_step = r.p_WStep.col(0);
  // freeze it 3 cm off where the MPC wants it
  const Eigen::Vector2d frozen = free_step + Eigen::Vector2d(0.03, -0.02);
  in.frozen_first_step_p_W = frozen;
  solveFootstepMpc(mpc, in, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  EXPECT_EQ(r.p_WStep.col(0), frozen);
  // the QP's variable for it is decoupled and rests at zero
  EXPECT_LT(std::abs(ws.qp_result.x(mpcStepIndex(mpc, 0, 0))), 1e-12);
  // the ZMP of its samples sits in its rectangle around the frozen position, and the next
  // step keeps its reach from it
  for (int k = 0; k < mpc.def.samples; ++k) EXPECT_LE(zmpViolation(mpc, in, r, k), 1e-9);
  expectStepsAllowed(mpc, in, r, 1e-9);
  EXPECT_NE(r.p_WStep.col(1), Eigen::Vector2d::Zero());
  // a walk that freezes each step 0.3 s before touchdown lands every step where it was frozen
  MpcWalker w(mpc, pose(0, 0.1), pose(0, -0.1), {0.0, 0.0}, 0.5);
  w.in.v_WComRef << 0.15, 0.0;
  w.freeze_before = 0.3;
  for (int k = 0; k < 80; ++k) {
    w.prepare();
    const bool was_frozen = w.frozen;
    const Eigen::Vector2d frozen_at = w.frozen_p_W;
    w.solve();
    ASSERT_EQ(w.res.status, FootstepMpcStatus::Optimal) << k;
    if (was_frozen) {
      EXPECT_EQ(w.res.p_WStep.col(0), frozen_at) << k;
    }
    w.advance();
  }
  EXPECT_GE(w.touchdowns, 6);
}

// --- warm start -------------------------------------------------------------------------

TEST(FootstepMpc, WarmStartGivesTheColdSolution) {
  const FootstepMpc& mpc = defaultMpc();
  MpcWalker w(mpc, pose(0, 0.1), pose(0, -0.1), {0.0, 0.0}, 0.5);
  w.in.v_WComRef << 0.2, 0.05;
  FootstepMpcWorkspace cold_ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult cold = makeFootstepMpcResult(mpc);
  long warm_iterations = 0, cold_iterations = 0, kept = 0;
  for (int k = 0; k < 120; ++k) {
    w.prepare();
    w.solve();
    ASSERT_EQ(w.res.status, FootstepMpcStatus::Optimal) << k;
    FootstepMpcInput cold_in = w.in;
    cold_in.warm_start = false;
    solveFootstepMpc(mpc, cold_in, cold_ws, cold);
    ASSERT_EQ(cold.status, FootstepMpcStatus::Optimal) << k;
    EXPECT_LT((w.res.jerk_W - cold.jerk_W).cwiseAbs().maxCoeff(), 1e-8) << k;
    EXPECT_LT((w.res.p_WStep - cold.p_WStep).cwiseAbs().maxCoeff(), 1e-10) << k;
    EXPECT_LT((w.res.slack_W - cold.slack_W).cwiseAbs().maxCoeff(), 1e-10) << k;
    warm_iterations += w.res.iterations;
    cold_iterations += cold.iterations;
    kept += w.res.warm_rows_kept;
    w.advance();
  }
  EXPECT_LT(warm_iterations, cold_iterations);
  EXPECT_GT(kept, 0);
  RecordProperty("warm_iterations", std::to_string(warm_iterations));
  RecordProperty("cold_iterations", std::to_string(cold_iterations));
  // the same input again: its own active set, no iteration at all
  w.prepare();
  w.solve();
  ASSERT_EQ(w.res.status, FootstepMpcStatus::Optimal);
  const int active = w.res.n_active;
  w.solve();
  EXPECT_EQ(w.res.iterations, 0);
  EXPECT_EQ(w.res.warm_rows_kept, active);
}

// --- bad input and bad parameters --------------------------------------------------------

TEST(FootstepMpc, InconsistentInputIsAStatusNamingTheField) {
  const FootstepMpc& mpc = defaultMpc();
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  const FootstepMpcInput good = pushedInput(mpc);
  solveFootstepMpc(mpc, good, ws, r);
  ASSERT_EQ(r.status, FootstepMpcStatus::Optimal);
  struct Case {
    const char* field;
    void (*spoil)(FootstepMpcInput&);
  };
  const Case cases[] = {
      {"x0_W", [](FootstepMpcInput& in) { in.x0_W(1, 0) = std::nan(""); }},
      {"v_WComRef", [](FootstepMpcInput& in) { in.v_WComRef(1) = INFINITY; }},
      {"num_steps", [](FootstepMpcInput& in) { in.num_steps = 3; }},
      {"support (entry)", [](FootstepMpcInput& in) { in.support(4) = 5; }},
      {"support (a previewed step carries no sample)",
       [](FootstepMpcInput& in) { in.support.setConstant(kMpcLeftSole); }},
      {"steps.reach_from", [](FootstepMpcInput& in) { in.steps[1].reach_from = 1; }},
      {"fixed_slack_samples", [](FootstepMpcInput& in) { in.fixed_slack_samples = 17; }},
      {"wall (normal not unit length)",
       [](FootstepMpcInput& in) { in.wall = WallLine{{0.0, 1.0}, {0.0, -2.0}}; }},
      {"frozen_first_step_p_W",
       [](FootstepMpcInput& in) { in.frozen_first_step_p_W = Eigen::Vector2d(NAN, 0.0); }},
  };
  for (const Case& c : cases) {
    FootstepMpcInput in = good;
    c.spoil(in);
    EXPECT_NO_THROW(solveFootstepMpc(mpc, in, ws, r));
    EXPECT_EQ(r.status, FootstepMpcStatus::InvalidInput) << c.field;
    ASSERT_NE(r.invalid_field, nullptr) << c.field;
    EXPECT_EQ(std::string(r.invalid_field), c.field);
  }
  // a workspace of another MPC
  FootstepMpcDef small = defaultFootstepMpcDef();
  small.samples = 8;
  FootstepMpcWorkspace other = makeFootstepMpcWorkspace(makeFootstepMpc(small));
  solveFootstepMpc(mpc, good, other, r);
  EXPECT_EQ(r.status, FootstepMpcStatus::InvalidInput);
  EXPECT_EQ(std::string(r.invalid_field), "workspace");
}

TEST(FootstepMpc, BadDefValuesThrowNamingTheField) {
  struct Case {
    const char* field;
    void (*spoil)(FootstepMpcDef&);
  };
  const Case cases[] = {
      {"FootstepMpcDef.samples", [](FootstepMpcDef& d) { d.samples = 0; }},
      {"FootstepMpcDef.period", [](FootstepMpcDef& d) { d.period = -0.1; }},
      {"FootstepMpcDef.com_height", [](FootstepMpcDef& d) { d.com_height = 0.0; }},
      {"FootstepMpcDef.gravity", [](FootstepMpcDef& d) { d.gravity = NAN; }},
      {"FootstepMpcDef.max_steps", [](FootstepMpcDef& d) { d.max_steps = -1; }},
      {"FootstepMpcDef.velocity_weight", [](FootstepMpcDef& d) { d.velocity_weight = -1.0; }},
      {"FootstepMpcDef.zmp_weight", [](FootstepMpcDef& d) { d.zmp_weight = 0.0; }},
      {"FootstepMpcDef.jerk_weight", [](FootstepMpcDef& d) { d.jerk_weight = 0.0; }},
      {"FootstepMpcDef.slack_weight", [](FootstepMpcDef& d) { d.slack_weight = INFINITY; }},
      {"FootstepMpcDef.support.x_max", [](FootstepMpcDef& d) { d.support.x_max = -0.1; }},
      {"FootstepMpcDef.support.y_min", [](FootstepMpcDef& d) { d.support.y_min = NAN; }},
      {"FootstepMpcDef.support_scale", [](FootstepMpcDef& d) { d.support_scale = 1.5; }},
      {"FootstepMpcDef.support_scale", [](FootstepMpcDef& d) { d.support_scale = 0.0; }},
      {"FootstepMpcDef.reach.width_max", [](FootstepMpcDef& d) { d.reach.width_max = 0.1; }},
      {"FootstepMpcDef.reach.forward", [](FootstepMpcDef& d) { d.reach.forward = -0.3; }},
      {"FootstepMpcDef.wall_clearance", [](FootstepMpcDef& d) { d.wall_clearance = -0.01; }},
      {"FootstepMpcDef.qp", [](FootstepMpcDef& d) { d.qp.feasibility_tol = 0.0; }},
  };
  for (const Case& c : cases) {
    FootstepMpcDef def = defaultFootstepMpcDef();
    c.spoil(def);
    try {
      makeFootstepMpc(def);
      ADD_FAILURE() << c.field << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string(c.field) + ":", 0), 0u)
          << "expected '" << c.field << "', got '" << e.what() << "'";
    }
  }
  EXPECT_NO_THROW(makeFootstepMpc(defaultFootstepMpcDef()));
}

}  // namespace
}  // namespace pushsim::control
