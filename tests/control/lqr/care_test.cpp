#include "control/lqr/care.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "control/lqr/controllability.hpp"
#include "control/lqr/lyapunov.hpp"

namespace pushsim::control {
namespace {

Eigen::MatrixXd randomMatrix(int rows, int cols, std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> d(0.0, scale);
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) M(i, j) = d(rng);
  }
  return M;
}

double riccatiResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& S) {
  return (A.transpose() * S + S * A - S * B * R.inverse() * B.transpose() * S + Q).norm();
}

// Drake's closed form: double integrator, Q = I, R = 1 -> K = [1, sqrt(3)]
TEST(Care, DoubleIntegratorClosedForm) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const CareResult r = solveCare(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  ASSERT_EQ(r.status, CareStatus::Ok) << r.message;
  EXPECT_NEAR(r.K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(r.K(0, 1), std::sqrt(3.0), 1e-12);
  Eigen::MatrixXd S(2, 2);
  S << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
  EXPECT_LT((r.S - S).norm(), 1e-12);
  EXPECT_LT(r.residual, 1e-14);
  // closed loop s^2 + sqrt(3) s + 1: eigenvalues -sqrt(3)/2 +- i/2
  ASSERT_EQ(r.closed_loop_eigenvalues.size(), 2);
  for (const auto& l : r.closed_loop_eigenvalues) {
    EXPECT_NEAR(l.real(), -std::sqrt(3.0) / 2.0, 1e-12);
    EXPECT_NEAR(std::abs(l.imag()), 0.5, 1e-12);
  }
}

// scalar: a s^2... x' = a x + b u, cost q x^2 + r u^2: s = r (a + sqrt(a^2 + b^2 q / r)) / b^2
TEST(Care, ScalarClosedFormForUnstableAndStablePlants) {
  for (double a : {-3.0, -0.1, 0.0, 0.5, 20.0}) {
    const double b = 2.0, q = 3.0, rr = 0.25;
    Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
    A << a;
    B << b;
    Q << q;
    R << rr;
    const CareResult r = solveCare(A, B, Q, R);
    ASSERT_EQ(r.status, CareStatus::Ok) << a << ": " << r.message;
    const double s = rr * (a + std::sqrt(a * a + b * b * q / rr)) / (b * b);
    EXPECT_NEAR(r.S(0, 0), s, 1e-12 * std::max(1.0, s)) << a;
    EXPECT_NEAR(r.max_real_eigenvalue, -std::sqrt(a * a + b * b * q / rr), 1e-10) << a;
  }
}

// random systems of growing size, with unstable modes and a wide spread of scales: residual at
// rounding level (the products of an n = 60 residual alone carry ~1e-12 relative error when Q
// is large), every closed-loop eigenvalue stable, the reported residual the true one
TEST(Care, RandomSystemsHaveTinyResidualAndStableClosedLoop) {
  std::mt19937 rng(7);
  for (int n : {2, 5, 12, 30, 60}) {
    for (int trial = 0; trial < 3; ++trial) {
      const int m = 1 + n / 3;
      const Eigen::MatrixXd A = randomMatrix(n, n, rng, 2.0);
      const Eigen::MatrixXd B = randomMatrix(n, m, rng);
      const Eigen::MatrixXd C = randomMatrix(n, n, rng);
      const Eigen::MatrixXd Q = C.transpose() * C * std::pow(10.0, trial);
      const Eigen::MatrixXd Rf = randomMatrix(m, m, rng);
      const Eigen::MatrixXd R = Rf * Rf.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m);
      const CareResult r = solveCare(A, B, Q, R);
      ASSERT_EQ(r.status, CareStatus::Ok) << n << "/" << trial << ": " << r.message;
      EXPECT_LT(r.residual, 1e-10) << n;
      EXPECT_NEAR(r.residual_abs, riccatiResidual(A, B, Q, R, r.S), 1e-9 * r.S.norm());
      EXPECT_LT(r.max_real_eigenvalue, 0.0);
      const Eigen::EigenSolver<Eigen::MatrixXd> cl(A - B * r.K, false);
      EXPECT_LT(cl.eigenvalues().real().maxCoeff(), 0.0);
      EXPECT_LT((r.S - r.S.transpose()).norm(), 1e-12 * r.S.norm());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(r.S).eigenvalues().minCoeff(),
                -1e-9 * r.S.norm());
      EXPECT_LT((r.K - R.inverse() * B.transpose() * r.S).norm(), 1e-9 * r.K.norm());
    }
  }
}

// the LQR optimum: the cost-to-go of the optimal gain, from the Lyapunov equation of the
// closed loop, is x0^T S x0, and any other stabilizing gain costs more
TEST(Care, GainIsOptimalAmongPerturbedGains) {
  std::mt19937 rng(11);
  const int n = 6, m = 2;
  const Eigen::MatrixXd A = randomMatrix(n, n, rng);
  const Eigen::MatrixXd B = randomMatrix(n, m, rng);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(m, m);
  const CareResult r = solveCare(A, B, Q, R);
  ASSERT_EQ(r.status, CareStatus::Ok);
  auto costOf = [&](const Eigen::MatrixXd& K) {
    const LyapunovResult l = solveLyapunov(A - B * K, Q + K.transpose() * R * K);
    return l.converged ? l.X.trace() : std::numeric_limits<double>::infinity();
  };
  const double best = costOf(r.K);
  EXPECT_NEAR(best, r.S.trace(), 1e-8 * best);
  for (int i = 0; i < 20; ++i) {
    EXPECT_GT(costOf(r.K + 0.01 * randomMatrix(m, n, rng)), best);
  }
}

TEST(Care, UncontrollableUnstableModeIsNotStabilizable) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, 2;  // the mode 2 is unstable and B cannot reach it
  B << 1, 0;
  const CareResult r = solveCare(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  EXPECT_EQ(r.status, CareStatus::NotStabilizable);
  EXPECT_NE(r.message.find("not stabilizable"), std::string::npos) << r.message;
  ASSERT_EQ(unstabilizableModes(A, B).size(), 1u);
  EXPECT_NEAR(unstabilizableModes(A, B)[0].eigenvalue.real(), 2.0, 1e-12);
}

TEST(Care, UncontrollableStableModeIsFine) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -2;
  B << 1, 0;
  const CareResult r = solveCare(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  ASSERT_EQ(r.status, CareStatus::Ok) << r.message;
  EXPECT_NEAR(r.S(1, 1), 0.25, 1e-12);  // -4 s + 1 = 0
  EXPECT_TRUE(unstabilizableModes(A, B).empty());
}

TEST(Care, UnseenIntegratorIsNotDetectable) {
  Eigen::MatrixXd A(2, 2), B(2, 2);
  A << 0, 0, 0, 1;  // the integrator x0 has no cost
  B.setIdentity();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2, 2);
  Q(1, 1) = 1.0;
  const CareResult r = solveCare(A, B, Q, Eigen::MatrixXd::Identity(2, 2));
  EXPECT_EQ(r.status, CareStatus::NotDetectable) << r.message;
}

TEST(Care, BadRAndQAreReportedNotThrown) {
  Eigen::MatrixXd A(2, 2), B(2, 2);
  A << 0, 1, 2, 0;
  B.setIdentity();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd R = I;
  R(1, 1) = -1.0;
  EXPECT_EQ(solveCare(A, B, I, R).status, CareStatus::RNotPositiveDefinite);
  R(1, 1) = 0.0;
  EXPECT_EQ(solveCare(A, B, I, R).status, CareStatus::RNotPositiveDefinite);
  R = I;
  R(0, 1) = 0.5;  // not symmetric
  EXPECT_EQ(solveCare(A, B, I, R).status, CareStatus::RNotPositiveDefinite);
  Eigen::MatrixXd Q = I;
  Q(0, 0) = -1.0;
  EXPECT_EQ(solveCare(A, B, Q, I).status, CareStatus::QNotPositiveSemidefinite);
  EXPECT_EQ(solveCare(A, B, Eigen::MatrixXd::Identity(3, 3), I).status, CareStatus::BadSize);
  Eigen::MatrixXd An = A;
  An(0, 0) = std::nan("");
  EXPECT_EQ(solveCare(An, B, I, I).status, CareStatus::BadSize);
}

TEST(Lyapunov, SolvesStableEquationsAndRejectsUnstableOnes) {
  std::mt19937 rng(3);
  for (int n : {1, 4, 20, 50}) {
    Eigen::MatrixXd A = randomMatrix(n, n, rng);
    A.diagonal().array() -= 1.5 * std::sqrt(static_cast<double>(n)) + 1.0;  // shift to stability
    ASSERT_LT(Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().real().maxCoeff(), 0.0);
    const Eigen::MatrixXd Cf = randomMatrix(n, n, rng);
    const Eigen::MatrixXd C = Cf * Cf.transpose();
    const LyapunovResult l = solveLyapunov(A, C);
    ASSERT_TRUE(l.converged) << n;
    EXPECT_LT((A.transpose() * l.X + l.X * A + C).norm(), 1e-11 * (C.norm() + l.X.norm())) << n;
    EXPECT_LT(l.residual, 1e-13);
  }
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, 0, -1;
  EXPECT_FALSE(solveLyapunov(A, Eigen::MatrixXd::Identity(2, 2)).converged);
}

}  // namespace
}  // namespace pushsim::control
