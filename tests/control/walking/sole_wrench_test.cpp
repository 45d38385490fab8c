#include "control/walking/sole_wrench.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/model/so3.hpp"

namespace pushsim::control {
namespace {

// a sole turned by yaw 0.4 and tilted a little, so that world and sole axes differ
Eigen::Matrix3d soleAxes() {
  return axisAngleRotation(Eigen::Vector3d::UnitZ(), 0.4) * axisAngleRotation(Eigen::Vector3d::UnitX(), 0.1);
}

// the wrench at the sole origin of a force f_S applied at the sole point (x, y, 0) plus a
// yaw moment nz_S, all given in sole axes
Vector6d wrenchAt(const Eigen::Matrix3d& R, double x, double y, const Eigen::Vector3d& f_S, double nz_S) {
  const Eigen::Vector3d f = R * f_S;
  const Eigen::Vector3d n = (R * Eigen::Vector3d(x, y, 0.0)).cross(f) + R * Eigen::Vector3d(0, 0, nz_S);
  Vector6d w;
  w << f, n;
  return w;
}

TEST(SoleWrench, CopIsTheApplicationPointOfTheForce) {
  const Eigen::Matrix3d R = soleAxes();
  const Vector6d w = wrenchAt(R, 0.08, -0.03, Eigen::Vector3d(12.0, -5.0, 300.0), 1.5);
  const Eigen::Vector2d cop = soleCop(w, R);
  EXPECT_NEAR(cop.x(), 0.08, 1e-14);
  EXPECT_NEAR(cop.y(), -0.03, 1e-14);
  EXPECT_TRUE(std::isnan(soleCop(wrenchAt(R, 0.0, 0.0, Eigen::Vector3d(0, 0, -1.0), 0.0), R).x()));
}

// the slacks of the rows are the load times the CoP's distance to each shrunk edge, and the
// friction margins of the pyramid
TEST(SoleWrench, RowSlacksAreDistancesToTheShrunkEdgesAndFrictionMargins) {
  const Eigen::Matrix3d R = soleAxes();
  const SoleRectangle sole;  // x [-0.07, 0.15], y [-0.05, 0.05]
  const double margin = 0.01, mu = 0.6, fz = 400.0, fx = 30.0, fy = -50.0;
  const double x = 0.1, y = 0.02;
  const Vector6d w = wrenchAt(R, x, y, Eigen::Vector3d(fx, fy, fz), 0.0);
  Eigen::MatrixXd C(kSoleWrenchRows, 6);
  Eigen::VectorXd d(kSoleWrenchRows);
  soleWrenchRows(sole, R, 25.0, margin, mu, C, d);
  const Eigen::VectorXd s = C * w - d;
  EXPECT_NEAR(s[0], fz - 25.0, 1e-9);
  EXPECT_NEAR(s[1], fz * (x - (sole.x_min + margin)), 1e-9);
  EXPECT_NEAR(s[2], fz * ((sole.x_max - margin) - x), 1e-9);
  EXPECT_NEAR(s[3], fz * (y - (sole.y_min + margin)), 1e-9);
  EXPECT_NEAR(s[4], fz * ((sole.y_max - margin) - y), 1e-9);
  EXPECT_NEAR(s[5], mu * fz + fx, 1e-9);
  EXPECT_NEAR(s[6], mu * fz - fx, 1e-9);
  EXPECT_NEAR(s[7], mu * fz + fy, 1e-9);
  EXPECT_NEAR(s[8], mu * fz - fy, 1e-9);
}

TEST(SoleWrench, TorsionRowsBoundTheYawMomentByTheLoad) {
  const Eigen::Matrix3d R = soleAxes();
  const double rho = 0.02, fz = 300.0, nz = 4.0;
  // the yaw moment about the sole normal does not depend on where the normal force acts
  const Vector6d w = wrenchAt(R, 0.05, 0.01, Eigen::Vector3d(0.0, 0.0, fz), nz);
  Eigen::MatrixXd C(kSoleTorsionRows, 6);
  Eigen::VectorXd d(kSoleTorsionRows);
  soleTorsionRows(R, rho, C, d);
  const Eigen::VectorXd s = C * w - d;
  EXPECT_NEAR(s[0], rho * fz - nz, 1e-9);
  EXPECT_NEAR(s[1], rho * fz + nz, 1e-9);
}

// the cost of a wrench is w_t |f_t|^2 + w_n f_n^2 + |n about the centre|^2 / L^2
TEST(SoleWrench, CostWeighsTangentialNormalAndMomentAboutTheCentre) {
  const Eigen::Matrix3d R = soleAxes();
  const SoleRectangle sole;
  const Eigen::Vector2d c = sole.center();
  const Eigen::Vector3d d_W = R * Eigen::Vector3d(c.x(), c.y(), 0.0);
  ContactForceDistributionDef def;
  def.tangential_weight = 2.0;
  def.normal_weight = 0.01;
  def.cop_length = 0.04;
  const Matrix6d Wc = soleWrenchCost(def, R, d_W);
  EXPECT_LT((Wc - Wc.transpose()).norm(), 1e-12);
  // a force through the centre: no moment about it
  const Vector6d centred = wrenchAt(R, c.x(), c.y(), Eigen::Vector3d(3.0, -4.0, 200.0), 0.0);
  EXPECT_NEAR(centred.dot(Wc * centred), 2.0 * 25.0 + 0.01 * 200.0 * 200.0, 1e-8);
  // the same force 0.02 m ahead of the centre: a moment 0.02 * 200 about s_y
  const Vector6d ahead = wrenchAt(R, c.x() + 0.02, c.y(), Eigen::Vector3d(0.0, 0.0, 200.0), 0.0);
  EXPECT_NEAR(ahead.dot(Wc * ahead), 0.01 * 200.0 * 200.0 + std::pow(0.02 * 200.0 / 0.04, 2), 1e-8);
}

TEST(SoleWrench, DefValidationNamesTheField) {
  ContactForceDistributionDef def;
  def.friction = -1.0;
  try {
    validateContactForceDistributionDef(def);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("friction"), std::string::npos);
  }
}

}  // namespace
}  // namespace pushsim::control
