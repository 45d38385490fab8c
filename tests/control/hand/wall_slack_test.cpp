#include "control/hand/wall_slack.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control/hand/force_qp1.hpp"
#include "tests/control/hand/hand_test_support.hpp"

namespace pushsim::control {
namespace {

// a wall on the robot's left (+y): its normal points out of it, towards -y
const Eigen::Vector3d kNormalW(0.0, -1.0, 0.0);

TEST(WallSlack, OnlyTheSlackAlongTheWallsNormalCounts) {
  Eigen::Matrix2Xd S(2, 4);
  S << 0.10, 0.00, 0.00, 0.01,  //
      0.00, -0.02, 0.03, -0.005;
  // along the wall (0.10 m ahead) and into it (+0.03 m) are nothing a push on the wall gives;
  // the largest away from the wall is 0.02 m
  EXPECT_DOUBLE_EQ(slackTowardsNormal(S, kNormalW), 0.02);
  EXPECT_DOUBLE_EQ(slackTowardsNormal(S, 7.0 * kNormalW), 0.02) << "the normal's length is not a scale";
  EXPECT_DOUBLE_EQ(slackTowardsNormal(S, -kNormalW), 0.03);
  EXPECT_EQ(slackTowardsNormal(S, Eigen::Vector3d::UnitZ()), 0.0) << "a floor shifts no ZMP by pushing";
  EXPECT_EQ(slackTowardsNormal(Eigen::Matrix2Xd::Zero(2, 16), kNormalW), 0.0);
}

TEST(WallSlack, AWallAt30DegreesTakesTheComponentAlongItsNormal) {
  const double a = 30.0 * 3.141592653589793 / 180.0;
  const Eigen::Vector3d n(std::sin(a), -std::cos(a), 0.0);
  Eigen::Matrix2Xd S(2, 1);
  S << 0.0, -0.04;
  EXPECT_NEAR(slackTowardsNormal(S, n), 0.04 * std::cos(a), 1e-15);
  // a tilted normal counts with its horizontal part only
  const Eigen::Vector3d tilted = (n + Eigen::Vector3d(0.0, 0.0, 0.5)).normalized();
  EXPECT_NEAR(slackTowardsNormal(S, tilted), 0.04 * std::cos(a), 1e-15);
}

// The measure is eq. 5.12 at f_z = 0. On an almost frictionless vertical wall the only force is
// along the normal, f_z = 0, and QP1 can give a shift exactly when the measure says so: dZ
// along +n by the measure's amount, nothing along -n or along the wall.
TEST(WallSlack, OnAFrictionlessWallQp1GivesExactlyTheShiftsTheMeasureCounts) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const HandDef def;
  int realised = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const double yaw = 0.6 * U(rng);
    const Eigen::Vector3d n(std::sin(yaw), -std::cos(yaw), 0.0);
    ContactCandidate c;
    c.p_WC = Eigen::Vector3d(0.3 * U(rng), 0.5, 1.0 + 0.2 * U(rng));
    c.R_CW = testing::frameWithNormal(n, 3.0 * U(rng));
    c.mu = 1e-9;
    c.fn_max = 1000.0;
    ComState com;
    com.p_WCom = Eigen::Vector3d(0.05 * U(rng), 0.05 * U(rng), 0.78);
    const Eigen::Vector2d t(-n.y(), n.x());
    const double along_n = 0.04 * U(rng), along_t = (trial % 3 == 0) ? 0.0 : 0.04 * U(rng);
    Eigen::Matrix2Xd S(2, 1);
    S.col(0) = along_n * n.head<2>() + along_t * t;
    const double measure = slackTowardsNormal(S, n);
    EXPECT_NEAR(measure, std::max(0.0, along_n), 1e-15);
    const HandForce f = solveQp1(def, com, S.col(0), c);
    const bool qp1_can = f.status == HandStatus::Optimal;
    if (along_t == 0.0 && along_n > 1e-4) {
      ASSERT_TRUE(qp1_can) << "a shift along +n is a push on the wall, trial " << trial;
      // f_xy = m g dZ / p_z (eq. 5.12 at f_z = 0)
      EXPECT_NEAR(f.f_W.dot(n), def.mass * def.gravity * measure / c.p_WC.z(), 1e-6 * (1.0 + f.f_W.norm()));
      ++realised;
    }
    if (along_n < -1e-4 || std::abs(along_t) > 1e-4) {
      EXPECT_FALSE(qp1_can) << "trial " << trial << ": along n " << along_n << ", along t " << along_t;
    }
  }
  EXPECT_GT(realised, 50);
}

}  // namespace
}  // namespace pushsim::control
