#include "control/walking/cart_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

constexpr double kZc = 0.78;  // the humanoid's standing CoM height [m]
constexpr double kT = 0.005;  // [s]
constexpr double kG = 9.81;   // [m/s^2]

TEST(CartTable, MatricesAreTheClosedForms) {
  const CartTable m = makeCartTable(kZc, kT, kG);
  EXPECT_EQ(m.com_height, kZc);
  EXPECT_EQ(m.period, kT);
  EXPECT_EQ(m.gravity, kG);
  Eigen::Matrix3d A;
  A << 1, kT, kT * kT / 2, 0, 1, kT, 0, 0, 1;
  EXPECT_LT((m.A - A).cwiseAbs().maxCoeff(), 1e-18);
  EXPECT_NEAR(m.B(0), kT * kT * kT / 6, 1e-20);
  EXPECT_NEAR(m.B(1), kT * kT / 2, 1e-20);
  EXPECT_NEAR(m.B(2), kT, 1e-20);
  EXPECT_EQ(m.C(0), 1.0);
  EXPECT_EQ(m.C(1), 0.0);
  EXPECT_NEAR(m.C(2), -kZc / kG, 1e-16);
  // A is the matrix exponential of the triple integrator [[0,1,0],[0,0,1],[0,0,0]] times T
  // (a nilpotent series that ends after the square), B its integral times [0, 0, 1]
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  N(0, 1) = N(1, 2) = 1.0;
  const Eigen::Matrix3d expNT = Eigen::Matrix3d::Identity() + N * kT + N * N * kT * kT / 2;
  EXPECT_LT((m.A - expNT).norm(), 1e-16);
}

// n steps of constant jerk land on the cubic c(t) = c0 + v0 t + a0 t^2/2 + u t^3/6 at t = nT
TEST(CartTable, ConstantJerkStepsFollowTheCubic) {
  const CartTable m = makeCartTable(kZc, kT, kG);
  const Eigen::Vector3d x0(0.12, -0.3, 0.8);
  const double u = -2.5;
  Eigen::Vector3d x = x0;
  for (int n = 1; n <= 400; ++n) {
    x = stepCartTable(m, x, u);
    const double t = n * kT;
    EXPECT_NEAR(x(0), x0(0) + x0(1) * t + x0(2) * t * t / 2 + u * t * t * t / 6, 1e-12) << n;
    EXPECT_NEAR(x(1), x0(1) + x0(2) * t + u * t * t / 2, 1e-12) << n;
    EXPECT_NEAR(x(2), x0(2) + u * t, 1e-12) << n;
  }
}

TEST(CartTable, InterpolationMatchesTheStepAtBothEndsAndIsTheExactMotion) {
  const CartTable m = makeCartTable(kZc, kT, kG);
  const Eigen::Vector3d x(-0.05, 0.4, -1.3);
  const double u = 7.0;
  EXPECT_EQ(cartTableStateAt(x, u, 0.0), x);
  // the same cubic in two roundings: a few ulp of |x| ~ 1
  EXPECT_LT((cartTableStateAt(x, u, kT) - stepCartTable(m, x, u)).cwiseAbs().maxCoeff(), 1e-15);
  // inside the period the interpolant is the motion: cd = dc/dtau, cdd = dcd/dtau,
  // dcdd/dtau = u (central differences of a cubic are exact up to the h^2 c''' / 6 term)
  const double h = 1e-6;
  for (double tau : {0.3e-3, 1.7e-3, 4.2e-3}) {
    const Eigen::Vector3d d =
        (cartTableStateAt(x, u, tau + h) - cartTableStateAt(x, u, tau - h)) / (2 * h);
    const Eigen::Vector3d s = cartTableStateAt(x, u, tau);
    EXPECT_NEAR(d(0), s(1), 1e-8) << tau;
    EXPECT_NEAR(d(1), s(2), 1e-8) << tau;
    EXPECT_NEAR(d(2), u, 1e-8) << tau;
  }
  // two half periods are one period
  const Eigen::Vector3d half = cartTableStateAt(x, u, kT / 2);
  EXPECT_LT((cartTableStateAt(half, u, kT / 2) - stepCartTable(m, x, u)).cwiseAbs().maxCoeff(),
            1e-15);
}

TEST(CartTable, ZmpOfACoMAtRestIsTheCoM) {
  const CartTable m = makeCartTable(kZc, kT, kG);
  for (double c : {-0.3, 0.0, 0.11}) {
    EXPECT_EQ(cartTableZmp(m, Eigen::Vector3d(c, 0.0, 0.0)), c);
    // velocity does not move the ZMP, acceleration does: p = c - (z_c / g) cdd (eq. 4.3)
    EXPECT_EQ(cartTableZmp(m, Eigen::Vector3d(c, 0.7, 0.0)), c);
    EXPECT_NEAR(cartTableZmp(m, Eigen::Vector3d(c, 0.0, 2.0)), c - kZc / kG * 2.0, 1e-16);
  }
}

TEST(CartTable, InvalidArgumentsThrowNamingThem) {
  const auto message = [](double zc, double T, double g) {
    try {
      makeCartTable(zc, T, g);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(0.0, kT, kG).find("com_height"), std::string::npos);
  EXPECT_NE(message(-1.0, kT, kG).find("com_height"), std::string::npos);
  EXPECT_NE(message(kZc, 0.0, kG).find("period"), std::string::npos);
  EXPECT_NE(message(kZc, std::nan(""), kG).find("period"), std::string::npos);
  EXPECT_NE(message(kZc, kT, -9.81).find("gravity"), std::string::npos);
  EXPECT_NE(message(kZc, kT, INFINITY).find("gravity"), std::string::npos);
  EXPECT_EQ(message(kZc, kT, kG), "");
}

}  // namespace
}  // namespace pushsim::control
