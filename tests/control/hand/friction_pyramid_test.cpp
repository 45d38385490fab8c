#include "control/hand/friction_pyramid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/control/hand/hand_test_support.hpp"

namespace pushsim::control {
namespace {

TEST(FrictionPyramid, ViolationInContactCoordinates) {
  ContactCandidate c;  // R = identity: f_C = f_W
  c.mu = 0.5;
  c.fn_max = 100.0;
  EXPECT_EQ(pyramidViolation(c, Eigen::Vector3d(0, 0, 0)), 0.0);
  EXPECT_EQ(pyramidViolation(c, Eigen::Vector3d(5, -5, 10)), 0.0);          // on the edges
  EXPECT_NEAR(pyramidViolation(c, Eigen::Vector3d(7, 0, 10)), 2.0, 1e-15);  // |f_b| - mu f_n
  EXPECT_NEAR(pyramidViolation(c, Eigen::Vector3d(0, -8, 10)), 3.0, 1e-15);
  EXPECT_NEAR(pyramidViolation(c, Eigen::Vector3d(0, 0, -4)), 4.0, 1e-15);    // pulling
  EXPECT_NEAR(pyramidViolation(c, Eigen::Vector3d(0, 0, 130)), 30.0, 1e-13);  // over fn_max
}

TEST(FrictionPyramid, RowsAgreeWithTheViolation) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N(0.0, 50.0);
  for (int trial = 0; trial < 500; ++trial) {
    ContactCandidate c;
    c.R_CW = testing::randomRotation(rng);
    c.mu = 0.1 + 0.9 * std::uniform_real_distribution<double>(0, 1)(rng);
    c.fn_max = 80.0;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(6, 3);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(6);
    writePyramidRows(c, C, d, 0);
    const Eigen::Vector3d f(N(rng), N(rng), N(rng));
    const double worst_row = -(C * f - d).minCoeff();
    // the rows are the pyramid conditions themselves, so both measures coincide
    EXPECT_NEAR(std::max(0.0, worst_row), pyramidViolation(c, f), 1e-12);
  }
}

TEST(FrictionPyramid, VerticalRangeIsAttainedAtPyramidVertices) {
  std::mt19937_64 rng(4);
  const HandDef def;
  for (int trial = 0; trial < 300; ++trial) {
    ContactCandidate c;
    c.R_CW = testing::randomRotation(rng);
    c.mu = 0.1 + 0.9 * std::uniform_real_distribution<double>(0, 1)(rng);
    c.fn_max = 150.0;
    // f_z is linear, so its extremes over the pyramid are at the apex or the 4 far corners
    double lo = 0.0;
    double hi = 0.0;
    for (int sb = -1; sb <= 1; sb += 2) {
      for (int st = -1; st <= 1; st += 2) {
        const Eigen::Vector3d f_C(sb * c.mu * c.fn_max, st * c.mu * c.fn_max, c.fn_max);
        const double f_z = (c.R_CW.transpose() * f_C).z();
        lo = std::min(lo, f_z);
        hi = std::max(hi, f_z);
      }
    }
    const VerticalRange r = verticalForceRange(def, c);
    EXPECT_NEAR(r.lo, lo, 1e-12);
    EXPECT_NEAR(r.hi, std::min(hi, def.mass * def.gravity - def.min_foot_load), 1e-12);
  }
}

TEST(FrictionPyramid, VerticalRangeIsCappedByTheFootLoad) {
  HandDef def;
  ContactCandidate c;  // normal straight up: f_z = f_n up to fn_max
  c.fn_max = 10000.0;
  const VerticalRange r = verticalForceRange(def, c);
  EXPECT_NEAR(r.hi, def.mass * def.gravity - def.min_foot_load, 1e-12);
}

}  // namespace
}  // namespace pushsim::control
