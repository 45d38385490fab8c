#include "control/hand/force_qp2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/hand/force_qp1.hpp"
#include "control/hand/force_qp2_exact.hpp"
#include "control/hand/friction_pyramid.hpp"
#include "control/hand/mccormick.hpp"
#include "control/hand/zmp_shift.hpp"
#include "tests/control/hand/hand_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::randomHandCase;
using testing::RandomHandCase;

TEST(ForceQp2McCormick, SolutionSatisfiesTheRelaxedProblem) {
  std::mt19937_64 rng(30);
  const HandDef def;
  const SlackBox box;
  Qp2Workspace ws = makeQp2Workspace();
  int optimal = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const Qp2Result r = solveQp2McCormick(def, c.com, c.dZ, box, c.contact, ws);
    ASSERT_TRUE(r.force.status == HandStatus::Optimal || r.force.status == HandStatus::Infeasible)
        << toString(r.force.status);
    if (r.force.status != HandStatus::Optimal) continue;
    ++optimal;
    const double tol = 1e-7 * (1.0 + c.contact.fn_max);
    EXPECT_LE(pyramidViolation(c.contact, r.force.f_W), tol) << trial;
    // the QP's slack is in its box and its W inside the McCormick envelope (eq. 5.18)
    const Qp2Check& k = r.check;
    EXPECT_TRUE((k.S_relaxed.array() >= box.lo.array() - 1e-12).all()) << trial;
    EXPECT_TRUE((k.S_relaxed.array() <= box.hi.array() + 1e-12).all()) << trial;
    const VerticalRange fr = verticalForceRange(def, c.contact);
    EXPECT_GE(r.force.f_W.z(), fr.lo - tol);
    EXPECT_LE(r.force.f_W.z(), fr.hi + tol);
    for (int j = 0; j < 2; ++j) {
      const McCormickBox mb{box.lo(j), box.hi(j), fr.lo, fr.hi};
      const WRange w = mcCormickRange(mb, k.S_relaxed(j), r.force.f_W.z());
      EXPECT_GE(k.W(j), w.lo - tol) << trial;
      EXPECT_LE(k.W(j), w.hi + tol) << trial;
    }
    // the gap report is |W - S f| / p_z
    const double gap =
        (k.W - k.S_relaxed * r.force.f_W.z()).cwiseAbs().maxCoeff() / c.contact.p_WC.z();
    EXPECT_NEAR(k.line_gap, gap, 1e-12 * (1.0 + gap));
  }
  EXPECT_GT(optimal, 600);
}

TEST(ForceQp2McCormick, TheForceRealisesAShiftInsideTheSlackBox) {
  // the envelope is exact in the force (force_qp2.hpp): the slack the force realises by
  // eq. 5.9 lies in the box, although the QP's own slack may not match W
  std::mt19937_64 rng(31);
  const HandDef def;
  const SlackBox box;
  Qp2Workspace ws = makeQp2Workspace();
  int with_gap = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const Qp2Result r = solveQp2McCormick(def, c.com, c.dZ, box, c.contact, ws);
    if (r.force.status != HandStatus::Optimal) continue;
    const Eigen::Vector2d shift = zmpShift(def, c.com, c.contact.p_WC, r.force.f_W);
    EXPECT_NEAR((shift - (c.dZ + r.force.S_z)).norm(), 0.0, 1e-14);
    EXPECT_LE(r.check.slack_box_violation, 1e-10) << trial;
    EXPECT_TRUE((r.force.S_z.array() >= box.lo.array() - 1e-10).all());
    EXPECT_TRUE((r.force.S_z.array() <= box.hi.array() + 1e-10).all());
    if (r.check.line_gap > 1e-3) ++with_gap;
  }
  // and the relaxation does leave W != S f in many solutions (the thesis' check is needed)
  EXPECT_GT(with_gap, 50);
}

TEST(ForceQp2McCormick, OrderedAgainstQp1AndTheExactQp2) {
  std::mt19937_64 rng(32);
  const HandDef def;
  const SlackBox box;
  Qp2Workspace ws = makeQp2Workspace();
  Qp2ExactWorkspace wx = makeQp2ExactWorkspace();
  // McCormick also pays slack_weight |S|^2 <= 2 * 0.02^2 slack_weight
  const double allowance = 2.0 * 0.02 * 0.02 * def.slack_weight + 1e-6;
  int qp1_ok = 0;
  int qp2_ok = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const HandForce q1 = solveQp1(def, c.com, c.dZ, c.contact);
    const Qp2Result q2 = solveQp2McCormick(def, c.com, c.dZ, box, c.contact, ws);
    const HandForce qe = solveQp2Exact(def, c.com, c.dZ, box, c.contact, wx);
    // QP1's force is QP2-feasible with S = 0; the exact set equals the relaxed one in force
    if (q1.status == HandStatus::Optimal) {
      ++qp1_ok;
      ASSERT_EQ(q2.force.status, HandStatus::Optimal) << trial;
      EXPECT_LE(q2.force.cost, q1.cost + allowance + 1e-9 * q1.cost) << trial;
    }
    ASSERT_EQ(q2.force.status == HandStatus::Optimal, qe.status == HandStatus::Optimal) << trial;
    if (qe.status == HandStatus::Optimal) {
      ++qp2_ok;
      EXPECT_NEAR(q2.force.cost, qe.cost, allowance + 1e-7 * (1.0 + qe.cost)) << trial;
    }
  }
  EXPECT_GT(qp2_ok, qp1_ok);
  EXPECT_GT(qp1_ok, 200);
}

TEST(ForceQp2McCormick, ShiftInsideTheSlackBoxNeedsNoForce) {
  std::mt19937_64 rng(33);
  const HandDef def;
  const SlackBox box;
  Qp2Workspace ws = makeQp2Workspace();
  for (int trial = 0; trial < 100; ++trial) {
    RandomHandCase c = randomHandCase(rng);
    c.dZ *= 0.02 / 0.05;  // |dZ| <= 0.02 per axis: S = -dZ makes the shift 0
    const Qp2Result r = solveQp2McCormick(def, c.com, c.dZ, box, c.contact, ws);
    ASSERT_EQ(r.force.status, HandStatus::Optimal);
    // slack_weight |S|^2 trades a tiny force for less slack: along the slack, the force
    // needed is about (m g / p_z) |dZ + S|, so the optimum keeps |dZ + S| near
    // eps / (m g / p_z)^2 |dZ| and |f| near (m g / p_z) of that
    const double k = def.mass * def.gravity / c.contact.p_WC.z();
    const double bias = def.slack_weight / (k * k) * c.dZ.norm();
    EXPECT_LE(r.force.f_W.norm(), 10.0 * k * bias + 1e-12) << trial;
    EXPECT_LE((r.force.S_z + c.dZ).norm(), 10.0 * bias + 1e-12) << trial;
  }
}

TEST(ForceQp2McCormick, CheckMeasuresAKnownGap) {
  // a force and slack chosen by hand: W - S f_z is known, so is the line gap
  const HandDef def;
  ComState com;
  ContactCandidate c;
  c.p_WC << 0.0, 0.5, 1.0;
  const Eigen::Vector2d dZ(0.0, -0.02);
  const Eigen::Vector3d f(1.0, -9.0, 5.0);
  const Eigen::Vector2d S(0.01, -0.01);
  const SlackBox box;
  const Qp2Check k = qp2Check(def, com, dZ, box, c, f, S);
  const double mg = def.mass * def.gravity;
  // W = m g (dZ + S) + A f_z - p_z f_xy, A = p_xy - a - dZ = (0, 0.52)
  EXPECT_NEAR(k.W.x(), mg * 0.01 + 0.0 * 5.0 - 1.0, 1e-12);
  EXPECT_NEAR(k.W.y(), mg * (-0.03) + 0.52 * 5.0 + 9.0, 1e-12);
  const double gap_x = k.W.x() - 0.01 * 5.0;
  const double gap_y = k.W.y() + 0.01 * 5.0;
  EXPECT_NEAR(k.line_gap, std::max(std::abs(gap_x), std::abs(gap_y)), 1e-12);
  EXPECT_NEAR(k.f_exact_W.x(), 1.0 + gap_x, 1e-12);
  EXPECT_NEAR(k.f_exact_W.y(), -9.0 + gap_y, 1e-12);
  // the exact force at (f_z, S) realises dZ + S by construction
  const Eigen::Vector2d shift = zmpShift(def, com, c.p_WC, k.f_exact_W);
  EXPECT_NEAR((shift - (dZ + S)).norm(), 0.0, 1e-14);
}

TEST(ForceQp2McCormick, BadInputIsReported) {
  Qp2Workspace ws = makeQp2Workspace();
  SlackBox box;
  box.hi.y() = -1.0;
  const Qp2Result r = solveQp2McCormick(HandDef{}, ComState{}, Eigen::Vector2d(0.01, 0), box,
                                        ContactCandidate{}, ws);
  EXPECT_EQ(r.force.status, HandStatus::InvalidInput);
  EXPECT_STREQ(r.force.invalid_field, "SlackBox");
}

}  // namespace
}  // namespace pushsim::control
