#include "control/lqr/dare.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "control/lqr/controllability.hpp"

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

Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

// one step of the Riccati difference equation (the finite-horizon value iteration)
Eigen::MatrixXd riccatiStep(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd S = R + B.transpose() * P * B;
  const Eigen::MatrixXd BtPA = B.transpose() * P * A;
  return A.transpose() * P * A - BtPA.transpose() * S.inverse() * BtPA + Q;
}

double rho(const Eigen::MatrixXd& M) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

// the cost-to-go matrix X = Ac^T X Ac + Q + K^T R K of the gain K, by a Kronecker solve
// (independent of the solver's Smith iteration); infinite when A - B K is not stable
double costOfGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                  const Eigen::MatrixXd& R, const Eigen::MatrixXd& K, const Eigen::VectorXd& x0) {
  const Eigen::MatrixXd Ac = A - B * K;
  if (!(rho(Ac) < 1.0)) return std::numeric_limits<double>::infinity();
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd W = Q + K.transpose() * R * K;
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(n * n, n * n);
  // vec(Ac^T X Ac) = (Ac^T kron Ac^T) vec(X)
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      L.block(i * n, j * n, n, n) -= Ac(j, i) * Ac.transpose();
    }
  }
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(W.data(), n * n);
  const Eigen::VectorXd xv = L.partialPivLu().solve(w);
  const Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(xv.data(), n, n);
  return x0.dot(X * x0);
}

// scalar x+ = a x + b u, cost q x^2 + r u^2: clearing the denominator of
// p = a^2 p - a^2 b^2 p^2 / (r + b^2 p) + q gives b^2 p^2 + (r (1 - a^2) - q b^2) p - q r = 0,
// whose positive root is the stabilizing solution, with k = a b p / (r + b^2 p)
TEST(Dare, ScalarClosedForm) {
  for (double a : {-1.7, -0.5, 0.0, 0.3, 1.0, 1.05, 4.0}) {
    const double b = 0.7, q = 2.0, r = 0.3;
    const DareResult res = solveDare(scalar(a), scalar(b), scalar(q), scalar(r));
    ASSERT_EQ(res.status, DareStatus::Ok) << a << ": " << res.message;
    const double beta = r * (1.0 - a * a) - q * b * b;
    const double p = (-beta + std::sqrt(beta * beta + 4.0 * b * b * q * r)) / (2.0 * b * b);
    const double k = a * b * p / (r + b * b * p);
    EXPECT_NEAR(res.P(0, 0), p, 1e-13 * std::max(1.0, p)) << a;
    EXPECT_NEAR(res.K(0, 0), k, 1e-13 * std::max(1.0, std::abs(k))) << a;
    EXPECT_NEAR(res.spectral_radius, std::abs(a - b * k), 1e-13) << a;
    EXPECT_LT(res.spectral_radius, 1.0) << a;
    EXPECT_LT(res.residual, 1e-14) << a;
    EXPECT_TRUE(res.message.empty());
  }
}

// a 2-state double integrator sampled at T = 0.1 s, against two independent checks:
// (1) value iteration (the Riccati difference equation from P = 0) run to its fixed point;
// (2) the symplectic matrix Z of the optimality conditions x+ = A x - G l+, l = Q x + A^T l+
//     (G = B R^-1 B^T) maps [x; l] to [x+; l+]; the stabilizing solution makes span [I; P]
//     invariant, Z [I; P] = [I; P] (A - B K), so the closed-loop poles are Z's eigenvalues
//     inside the unit circle (the others are their reciprocals).
TEST(Dare, DoubleIntegratorMatchesValueIterationAndTheSymplecticInvariant) {
  const double T = 0.1;
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, T, 0, 1;
  B << T * T / 2, T;
  const Eigen::MatrixXd Q = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  const Eigen::MatrixXd R = scalar(0.1);
  const DareResult res = solveDare(A, B, Q, R);
  ASSERT_EQ(res.status, DareStatus::Ok) << res.message;
  EXPECT_LT(res.residual, 1e-10);
  EXPECT_LT(res.spectral_radius, 1.0);
  EXPECT_LT(res.iterations, 20);

  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(2, 2);
  int steps = 0;
  for (; steps < 100000; ++steps) {
    const Eigen::MatrixXd next = riccatiStep(A, B, Q, R, P);
    const double change = (next - P).norm();
    P = next;
    if (change < 1e-15 * P.norm()) break;
  }
  ASSERT_LT(steps, 100000);
  EXPECT_LT((res.P - P).norm(), 1e-11 * P.norm()) << "value iteration took " << steps;

  const Eigen::MatrixXd G = B * R.inverse() * B.transpose();
  const Eigen::MatrixXd AinvT = A.transpose().inverse();
  Eigen::MatrixXd Z(4, 4);
  Z << A + G * AinvT * Q, -G * AinvT, -AinvT * Q, AinvT;
  Eigen::MatrixXd IP(4, 2);
  IP << Eigen::MatrixXd::Identity(2, 2), res.P;
  const Eigen::MatrixXd Ac = A - B * res.K;
  EXPECT_LT((Z * IP - IP * Ac).norm(), 1e-11 * Z.norm() * IP.norm());
  std::vector<double> inside;
  const Eigen::VectorXcd z_eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(Z, false).eigenvalues();
  for (const auto& l : z_eigenvalues) {
    if (std::abs(l) < 1.0) inside.push_back(std::abs(l));
  }
  ASSERT_EQ(inside.size(), 2u);
  std::vector<double> closed;
  for (const auto& l : res.closed_loop_eigenvalues) closed.push_back(std::abs(l));
  std::sort(inside.begin(), inside.end());
  std::sort(closed.begin(), closed.end());
  EXPECT_NEAR(inside[0], closed[0], 1e-10);
  EXPECT_NEAR(inside[1], closed[1], 1e-10);
}

// random systems with unstable modes: the residual is at rounding level and the one
// reported is the true one, P is symmetric positive semidefinite, K is its gain, the closed
// loop is stable
TEST(Dare, RandomSystemsHaveTinyResidualAndStableClosedLoop) {
  std::mt19937 rng(3);
  for (int n : {1, 2, 4, 7, 12}) {
    for (int trial = 0; trial < 4; ++trial) {
      const int m = 1 + (n + trial) % 3;
      const Eigen::MatrixXd A = randomMatrix(n, n, rng, 1.5 / std::sqrt(n));
      const Eigen::MatrixXd B = randomMatrix(n, m, rng);
      const Eigen::MatrixXd C = randomMatrix(n, n, rng);
      const Eigen::MatrixXd Q = C.transpose() * C * std::pow(10.0, trial - 1);
      const Eigen::MatrixXd Rf = randomMatrix(m, m, rng);
      const Eigen::MatrixXd R = Rf * Rf.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m);
      const DareResult res = solveDare(A, B, Q, R);
      ASSERT_EQ(res.status, DareStatus::Ok) << n << "/" << trial << ": " << res.message;
      EXPECT_LT(res.residual, 1e-10) << n << "/" << trial;
      const Eigen::MatrixXd F = riccatiStep(A, B, Q, R, res.P) - res.P;
      EXPECT_NEAR(res.residual_abs, F.norm(), 1e-9 * res.P.norm()) << n << "/" << trial;
      EXPECT_LT(res.spectral_radius, 1.0);
      EXPECT_NEAR(res.spectral_radius, rho(A - B * res.K), 1e-12);
      EXPECT_LT((res.P - res.P.transpose()).norm(), 1e-13 * res.P.norm());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(res.P).eigenvalues().minCoeff(),
                -1e-10 * res.P.norm());
      const Eigen::MatrixXd K =
          (R + B.transpose() * res.P * B).inverse() * B.transpose() * res.P * A;
      EXPECT_LT((res.K - K).norm(), 1e-9 * std::max(1.0, K.norm()));
    }
  }
}

// the LQR optimum: the cost of the optimal gain from x0 is x0^T P x0, and any other gain
// (perturbed, still stabilizing or not) costs more
TEST(Dare, GainIsOptimalAmongPerturbedGains) {
  std::mt19937 rng(5);
  const int n = 5, m = 2;
  const Eigen::MatrixXd A = randomMatrix(n, n, rng, 0.8);
  const Eigen::MatrixXd B = randomMatrix(n, m, rng);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(m, m);
  const DareResult res = solveDare(A, B, Q, R);
  ASSERT_EQ(res.status, DareStatus::Ok) << res.message;
  for (int i = 0; i < 10; ++i) {
    const Eigen::VectorXd x0 = randomMatrix(n, 1, rng);
    const double best = costOfGain(A, B, Q, R, res.K, x0);
    EXPECT_NEAR(best, x0.dot(res.P * x0), 1e-10 * best);
    EXPECT_GT(costOfGain(A, B, Q, R, res.K + 0.01 * randomMatrix(m, n, rng), x0), best);
  }
}

// mode 1.2 is unstable and B cannot reach it: no gain stabilizes the system
TEST(Dare, UncontrollableUnstableModeIsNotStabilizable) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1.2, 0, 0, 0.5;
  B << 0, 1;
  const DareResult res = solveDare(A, B, Eigen::MatrixXd::Identity(2, 2), scalar(1.0));
  EXPECT_EQ(res.status, DareStatus::NotStabilizable);
  EXPECT_NE(res.message.find("not stabilizable"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("1.2"), std::string::npos) << res.message;
  ASSERT_EQ(unstabilizableModesDiscrete(A, B).size(), 1u);
  EXPECT_NEAR(unstabilizableModesDiscrete(A, B)[0].eigenvalue.real(), 1.2, 1e-12);
}

// the discrete PBH test looks outside the unit circle, the continuous one right of the axis
TEST(Dare, DiscretePbhTestsTheModesOutsideTheUnitCircle) {
  const Eigen::MatrixXd B = Eigen::Vector2d(0.0, 1.0);
  const Eigen::MatrixXd A_slow = Eigen::Vector2d(0.5, 1.2).asDiagonal();  // 0.5 unreachable
  EXPECT_TRUE(unstabilizableModesDiscrete(A_slow, B).empty());
  EXPECT_EQ(unstabilizableModes(A_slow, B).size(), 1u);
  const Eigen::MatrixXd A_flip = Eigen::Vector2d(-1.5, 0.3).asDiagonal();  // -1.5 unreachable
  ASSERT_EQ(unstabilizableModesDiscrete(A_flip, B).size(), 1u);
  EXPECT_NEAR(unstabilizableModesDiscrete(A_flip, B)[0].eigenvalue.real(), -1.5, 1e-12);
  EXPECT_TRUE(unstabilizableModes(A_flip, B).empty());
}

// an uncontrollable mode on the unit circle cannot be stabilized either
TEST(Dare, UncontrollableModeOnTheUnitCircleIsNotStabilizable) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << -1.0, 0, 0, 2.0;
  B << 0, 1;
  const DareResult res = solveDare(A, B, Eigen::MatrixXd::Identity(2, 2), scalar(1.0));
  EXPECT_EQ(res.status, DareStatus::NotStabilizable) << res.message;
}

// an uncontrollable but stable mode is fine: its block of P solves the Stein equation alone,
// p22 = 0.5^2 p22 + 1, so p22 = 4/3, and it costs no input
TEST(Dare, UncontrollableStableModeIsFine) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1.1, 0, 0, 0.5;
  B << 1, 0;
  const DareResult res = solveDare(A, B, Eigen::MatrixXd::Identity(2, 2), scalar(1.0));
  ASSERT_EQ(res.status, DareStatus::Ok) << res.message;
  EXPECT_NEAR(res.P(1, 1), 4.0 / 3.0, 1e-13);
  EXPECT_NEAR(res.K(0, 1), 0.0, 1e-13);
  EXPECT_LT(res.spectral_radius, 1.0);
}

// the unstable mode 1.5 has no cost: P = 0 on it solves the DARE but does not stabilize, and
// the doubling (which needs detectability) finds that one
TEST(Dare, UnseenUnstableModeIsNotDetectable) {
  const Eigen::MatrixXd A = Eigen::Vector2d(1.5, 0.5).asDiagonal();
  const Eigen::MatrixXd B = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd Q = Eigen::Vector2d(0.0, 1.0).asDiagonal();
  const DareResult res = solveDare(A, B, Q, Eigen::MatrixXd::Identity(2, 2));
  EXPECT_EQ(res.status, DareStatus::NotDetectable) << res.message;
  EXPECT_NE(res.message.find("not detectable"), std::string::npos) << res.message;
}

TEST(Dare, TooFewIterationsIsNotConverged) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0.01, 0, 1;
  B << 0.00005, 0.01;
  DareDef def;
  def.max_iterations = 2;
  const DareResult res = solveDare(A, B, Eigen::MatrixXd::Identity(2, 2), scalar(1.0), def);
  EXPECT_EQ(res.status, DareStatus::NotConverged) << res.message;
  EXPECT_FALSE(res.message.empty());
  EXPECT_EQ(res.iterations, 2);
}

TEST(Dare, MalformedInputThrows) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(2, 1);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd R = scalar(1.0);
  EXPECT_NO_THROW(solveDare(A, B, Q, R));
  // sizes
  EXPECT_THROW(solveDare(Eigen::MatrixXd::Identity(2, 3), B, Q, R), std::invalid_argument);
  EXPECT_THROW(solveDare(A, Eigen::MatrixXd::Ones(3, 1), Q, R), std::invalid_argument);
  EXPECT_THROW(solveDare(A, B, Eigen::MatrixXd::Identity(3, 3), R), std::invalid_argument);
  EXPECT_THROW(solveDare(A, B, Q, Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
  EXPECT_THROW(solveDare(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(0, 0), R),
               std::invalid_argument);
  // non-finite entries
  Eigen::MatrixXd A_nan = A;
  A_nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solveDare(A_nan, B, Q, R), std::invalid_argument);
  // Q not symmetric, Q indefinite
  Eigen::MatrixXd Q_asym = Q;
  Q_asym(0, 1) = 0.5;
  EXPECT_THROW(solveDare(A, B, Q_asym, R), std::invalid_argument);
  EXPECT_THROW(solveDare(A, B, Eigen::Vector2d(1.0, -0.1).asDiagonal().toDenseMatrix(), R),
               std::invalid_argument);
  // R not positive definite, R not symmetric
  EXPECT_THROW(solveDare(A, B, Q, scalar(0.0)), std::invalid_argument);
  EXPECT_THROW(solveDare(A, B, Q, scalar(-1.0)), std::invalid_argument);
  Eigen::MatrixXd R2(2, 2);
  R2 << 1, 0.3, 0.2, 1;
  EXPECT_THROW(solveDare(A, Eigen::MatrixXd::Identity(2, 2), Q, R2), std::invalid_argument);
  // bad settings
  DareDef def;
  def.max_iterations = 0;
  EXPECT_THROW(solveDare(A, B, Q, R, def), std::invalid_argument);
  try {
    solveDare(A, B, Q_asym, R);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Q is not symmetric"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::control
