#include "control/hand/force_qp2_exact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "control/hand/force_qp1.hpp"
#include "control/hand/friction_pyramid.hpp"
#include "control/hand/zmp_shift.hpp"
#include "tests/control/hand/hand_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::randomHandCase;
using testing::RandomHandCase;

TEST(ForceQp2Exact, ForceRealisesDzPlusSlackInsideTheBoxAndPyramid) {
  std::mt19937_64 rng(40);
  const HandDef def;
  const SlackBox box;
  Qp2ExactWorkspace ws = makeQp2ExactWorkspace();
  int optimal = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const HandForce f = solveQp2Exact(def, c.com, c.dZ, box, c.contact, ws);
    ASSERT_TRUE(f.status == HandStatus::Optimal || f.status == HandStatus::Infeasible);
    if (f.status != HandStatus::Optimal) continue;
    ++optimal;
    // eq. 5.9 with the returned force gives dZ + S_z exactly, with S_z in its box
    const Eigen::Vector2d shift = zmpShift(def, c.com, c.contact.p_WC, f.f_W);
    EXPECT_NEAR((shift - (c.dZ + f.S_z)).lpNorm<Eigen::Infinity>(), 0.0, 1e-14);
    EXPECT_TRUE((f.S_z.array() >= box.lo.array() - 1e-10).all()) << trial;
    EXPECT_TRUE((f.S_z.array() <= box.hi.array() + 1e-10).all()) << trial;
    EXPECT_LE(pyramidViolation(c.contact, f.f_W), 1e-7 * (1.0 + c.contact.fn_max)) << trial;
    EXPECT_LE(f.f_W.z(), def.mass * def.gravity - def.min_foot_load + 1e-9);
  }
  EXPECT_GT(optimal, 600);
}

TEST(ForceQp2Exact, AZeroSlackBoxIsQp1) {
  std::mt19937_64 rng(41);
  const HandDef def;
  SlackBox none;
  none.lo.setZero();
  none.hi.setZero();
  Qp2ExactWorkspace ws = makeQp2ExactWorkspace();
  int optimal = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const HandForce q1 = solveQp1(def, c.com, c.dZ, c.contact);
    const HandForce qe = solveQp2Exact(def, c.com, c.dZ, none, c.contact, ws);
    ASSERT_EQ(q1.status, qe.status) << trial;
    if (q1.status != HandStatus::Optimal) continue;
    ++optimal;
    EXPECT_LE((q1.f_W - qe.f_W).norm(), 1e-7 * (1.0 + q1.f_W.norm())) << trial;
    EXPECT_NEAR(q1.cost, qe.cost, 1e-7 * (1.0 + q1.cost)) << trial;
  }
  EXPECT_GT(optimal, 200);
}

TEST(ForceQp2Exact, NoPointOfTheUnrelaxedProblemBeatsIt) {
  // brute force over (f_z, S_x, S_y): the unrelaxed eq. 5.17 gives the force, which must
  // lie in the pyramid. No grid point may be cheaper than the QP, and a feasible grid
  // point means the QP is feasible.
  std::mt19937_64 rng(42);
  const HandDef def;
  const SlackBox box;
  Qp2ExactWorkspace ws = makeQp2ExactWorkspace();
  const double mg = def.mass * def.gravity;
  int scanned_feasible = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const RandomHandCase c = randomHandCase(rng);
    const HandForce f = solveQp2Exact(def, c.com, c.dZ, box, c.contact, ws);
    const VerticalRange fr = verticalForceRange(def, c.contact);
    const Eigen::Vector2d A = c.contact.p_WC.head<2>() - zmpLipm(def, c.com) - c.dZ;
    double best = std::numeric_limits<double>::infinity();
    constexpr int kF = 300;
    constexpr int kS = 30;
    for (int i = 0; i <= kF; ++i) {
      const double f_z = fr.lo + (fr.hi - fr.lo) * i / kF;
      for (int a = 0; a <= kS; ++a) {
        for (int b = 0; b <= kS; ++b) {
          const Eigen::Vector2d S(box.lo.x() + (box.hi.x() - box.lo.x()) * a / kS,
                                  box.lo.y() + (box.hi.y() - box.lo.y()) * b / kS);
          Eigen::Vector3d force;
          force.head<2>() = (A * f_z + mg * c.dZ + (mg - f_z) * S) / c.contact.p_WC.z();
          force.z() = f_z;
          if (pyramidViolation(c.contact, force) > 1e-9) continue;
          const Eigen::Vector3d fc = c.contact.R_CW * force;
          best = std::min(best, fc.x() * fc.x() + fc.y() * fc.y() + def.kappa * fc.z() * fc.z());
        }
      }
    }
    if (std::isfinite(best)) {
      ++scanned_feasible;
      ASSERT_EQ(f.status, HandStatus::Optimal) << trial;
      EXPECT_GE(best, f.cost - 1e-7 * (1.0 + f.cost)) << trial;
    }
  }
  EXPECT_GT(scanned_feasible, 10);
}

TEST(ForceQp2Exact, BadInputIsReported) {
  Qp2ExactWorkspace ws = makeQp2ExactWorkspace();
  ComState com;
  com.p_WCom.z() = 0.0;
  const HandForce f =
      solveQp2Exact(HandDef{}, com, Eigen::Vector2d(0.01, 0), SlackBox{}, ContactCandidate{}, ws);
  EXPECT_EQ(f.status, HandStatus::InvalidInput);
  EXPECT_STREQ(f.invalid_field, "ComState.p_WCom");
}

}  // namespace
}  // namespace pushsim::control
