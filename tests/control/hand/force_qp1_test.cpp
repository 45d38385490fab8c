#include "control/hand/force_qp1.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "control/hand/friction_pyramid.hpp"
#include "control/qp/qp_solver.hpp"
#include "tests/control/hand/hand_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::randomHandCase;
using testing::RandomHandCase;

// cost of the force on the line at f_z, or +inf outside the pyramid / foot-load limit,
// computed from the line and the pyramid directly (not from Qp1Scalar)
double scanCost(const HandDef& def, const RandomHandCase& c, double f_z, double tol) {
  const ForceLine line = forceLine(def, c.com, c.dZ, c.contact.p_WC);
  const Eigen::Vector3d f = line.u_W + line.v_W * f_z;
  if (pyramidViolation(c.contact, f) > tol) return std::numeric_limits<double>::infinity();
  if (f.z() > def.mass * def.gravity - def.min_foot_load)
    return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d fc = c.contact.R_CW * f;
  return fc.x() * fc.x() + fc.y() * fc.y() + def.kappa * fc.z() * fc.z();
}

// brute force: a fine scan of f_z over the range any pyramid force can have
struct Scan {
  bool feasible = false;
  double best_cost = std::numeric_limits<double>::infinity();
  double best_fz = 0.0;
};
Scan bruteForceScan(const HandDef& def, const RandomHandCase& c, int samples) {
  const double span = std::sqrt(3.0) * c.contact.fn_max * 1.5;  // |f| <= sqrt(1 + 2 mu^2) fn_max
  Scan s;
  for (int k = 0; k <= samples; ++k) {
    const double f_z = -span + 2.0 * span * k / samples;
    const double cost = scanCost(def, c, f_z, 1e-9);
    if (cost < s.best_cost) {
      s.best_cost = cost;
      s.best_fz = f_z;
      s.feasible = true;
    }
  }
  return s;
}

TEST(ForceQp1, ForceShiftsTheZmpByDzAndStaysInThePyramid) {
  std::mt19937_64 rng(10);
  const HandDef def;
  int optimal = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const HandForce f = solveQp1(def, c.com, c.dZ, c.contact);
    ASSERT_NE(f.status, HandStatus::InvalidInput);
    if (f.status != HandStatus::Optimal) continue;
    ++optimal;
    // eq. 5.9 applied to the returned force gives back the requested shift
    const Eigen::Vector2d shift = zmpShift(def, c.com, c.contact.p_WC, f.f_W);
    EXPECT_NEAR((shift - c.dZ).lpNorm<Eigen::Infinity>(), 0.0, 1e-12) << trial;
    EXPECT_LE(pyramidViolation(c.contact, f.f_W), 1e-9 * (1.0 + c.contact.fn_max)) << trial;
    EXPECT_NEAR((c.contact.R_CW * f.f_W - f.f_C).norm(), 0.0, 1e-10);
    const double cost =
        f.f_C.x() * f.f_C.x() + f.f_C.y() * f.f_C.y() + def.kappa * f.f_C.z() * f.f_C.z();
    EXPECT_NEAR(f.cost, cost, 1e-9 * (1.0 + cost));
    EXPECT_EQ(f.S_z.norm(), 0.0);
  }
  EXPECT_GT(optimal, 300);
}

TEST(ForceQp1, OptimumMatchesABruteForceScanOverFz) {
  std::mt19937_64 rng(11);
  for (double kappa : {0.05, 1.0, 4.0}) {
    HandDef def;
    def.kappa = kappa;
    int compared = 0;
    int infeasible = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const RandomHandCase c = randomHandCase(rng);
      const HandForce f = solveQp1(def, c.com, c.dZ, c.contact);
      const Scan scan = bruteForceScan(def, c, 20000);
      if (f.status == HandStatus::Infeasible) {
        // the feasible set may be a tiny interval the scan can miss, but the scan must not
        // find a feasible point the closed form missed
        EXPECT_FALSE(scan.feasible) << "trial " << trial << " scan cost " << scan.best_cost;
        ++infeasible;
        continue;
      }
      ASSERT_EQ(f.status, HandStatus::Optimal);
      if (!scan.feasible) continue;  // feasible interval narrower than the scan step
      ++compared;
      // the scan never beats the optimum, and gets close to it
      EXPECT_GE(scan.best_cost, f.cost - 1e-9 * (1.0 + f.cost)) << trial;
      // a grid point lies within one step of the optimum f*, where the cost rises by at
      // most |cost'(f*)| step + (cost''/2) step^2 (cost = |K^1/2 (alpha + beta f)|^2)
      const double step = 2.0 * std::sqrt(3.0) * c.contact.fn_max * 1.5 / 20000;
      const ForceLine line = forceLine(def, c.com, c.dZ, c.contact.p_WC);
      const Eigen::Vector3d k_diag(1.0, 1.0, kappa);
      const Eigen::Vector3d beta = c.contact.R_CW * line.v_W;
      const Eigen::Vector3d f_C = c.contact.R_CW * f.f_W;
      const double slope = 2.0 * std::abs(beta.dot(k_diag.cwiseProduct(f_C)));
      const double curvature = 2.0 * beta.dot(k_diag.cwiseProduct(beta));
      EXPECT_LE(scan.best_cost - f.cost, slope * step + 0.5 * curvature * step * step + 1e-9)
          << trial;
    }
    EXPECT_GT(compared, 25) << "kappa " << kappa;
    EXPECT_GT(infeasible, 25) << "kappa " << kappa;
  }
}

TEST(ForceQp1, ClosedFormEqualsTheGoldfarbIdnaniSolution) {
  std::mt19937_64 rng(12);
  const HandDef def;
  QpProblem qp = makeQpProblem({1, 0, Qp1Scalar::kRows});
  QpWorkspace ws = makeQpWorkspace({1, 0, Qp1Scalar::kRows});
  QpResult res = makeQpResult({1, 0, Qp1Scalar::kRows});
  int both_optimal = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const Qp1Scalar s = qp1Scalar(def, c.com, c.dZ, c.contact);
    // the same 1-D problem in QP form: 1/2 (2h) f^2 + (2l) f s.t. c f >= e
    qp.H(0, 0) = 2.0 * s.h;
    qp.g(0) = 2.0 * s.l;
    for (int i = 0; i < Qp1Scalar::kRows; ++i) {
      qp.C_in(i, 0) = s.c[static_cast<std::size_t>(i)];
      qp.d_in(i) = s.e[static_cast<std::size_t>(i)];
    }
    solveQp(qp, defaultQpSettings(), ws, res);
    const HandForce f = solveQp1(def, c.com, c.dZ, c.contact);
    if (res.status == QpStatus::Optimal && f.status == HandStatus::Optimal) {
      ++both_optimal;
      EXPECT_NEAR(f.f_W.z(), res.x(0), 1e-8 * (1.0 + std::abs(res.x(0)))) << trial;
      EXPECT_NEAR(f.cost, res.objective + s.c0, 1e-7 * (1.0 + f.cost)) << trial;
    } else {
      EXPECT_EQ(res.status, QpStatus::Infeasible) << trial;
      EXPECT_EQ(f.status, HandStatus::Infeasible) << trial;
    }
  }
  EXPECT_GT(both_optimal, 300);
}

TEST(ForceQp1, ZeroShiftNeedsNoForce) {
  std::mt19937_64 rng(13);
  const HandDef def;
  for (int trial = 0; trial < 100; ++trial) {
    RandomHandCase c = randomHandCase(rng);
    c.dZ.setZero();
    const HandForce f = solveQp1(def, c.com, c.dZ, c.contact);
    ASSERT_EQ(f.status, HandStatus::Optimal);
    EXPECT_EQ(f.f_W.norm(), 0.0);
    EXPECT_EQ(f.cost, 0.0);
  }
}

TEST(ForceQp1, HandWorkedWallExample) {
  // wall to the left (normal -y), contact 0.5 m to the side at 1 m, CoM at rest over the
  // origin. dZ = (0, -0.02): eq. 5.12 gives f_y = ((0.5 + 0.02) f_z - m g 0.02) / 1,
  // f_x = 0. Contact frame b = x, t = z, n = -y: f_b = 0, f_t = f_z, f_n = -f_y.
  // Cost f_z^2 + f_y^2 (kappa = 1) along the line is minimal at
  // f_z = 0.52 * 0.02 m g / (1 + 0.52^2), inside the pyramid for mu = 1.
  HandDef def;
  ComState com;
  com.p_WCom << 0, 0, 0.78;
  ContactCandidate wall;
  wall.p_WC << 0, 0.5, 1.0;
  wall.R_CW << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  wall.mu = 1.0;
  const Eigen::Vector2d dZ(0.0, -0.02);
  const HandForce f = solveQp1(def, com, dZ, wall);
  ASSERT_EQ(f.status, HandStatus::Optimal);
  const double mg = def.mass * def.gravity;
  const double f_z = 0.52 * 0.02 * mg / (1.0 + 0.52 * 0.52);
  const double f_y = 0.52 * f_z - 0.02 * mg;
  EXPECT_NEAR(f.f_W.z(), f_z, 1e-12);
  EXPECT_NEAR(f.f_W.y(), f_y, 1e-12);
  EXPECT_NEAR(f.f_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.f_C.z(), -f_y, 1e-12);  // pushing the wall: f_n > 0
  EXPECT_GT(f.f_C.z(), 0.0);
  // with little friction the tangential part f_t = f_z is capped: |f_z| <= mu f_n
  wall.mu = 0.1;
  const HandForce g = solveQp1(def, com, dZ, wall);
  ASSERT_EQ(g.status, HandStatus::Optimal);
  // on the edge f_z = mu (-f_y) = mu (0.02 m g - 0.52 f_z)
  EXPECT_NEAR(g.f_W.z(), 0.1 * 0.02 * mg / (1.0 + 0.1 * 0.52), 1e-12);
  // a shift towards the wall would need the hand to pull: infeasible
  const HandForce h = solveQp1(def, com, Eigen::Vector2d(0.0, 0.02), wall);
  EXPECT_EQ(h.status, HandStatus::Infeasible);
}

TEST(ForceQp1, BadInputIsReportedNotSolved) {
  const HandDef def;
  ContactCandidate c;
  c.mu = -1.0;
  const HandForce f = solveQp1(def, ComState{}, Eigen::Vector2d(0.01, 0.0), c);
  EXPECT_EQ(f.status, HandStatus::InvalidInput);
  EXPECT_STREQ(f.invalid_field, "ContactCandidate.mu");
}

}  // namespace
}  // namespace pushsim::control
