#include "control/lqr/lqr_design.hpp"

#include <gtest/gtest.h>

#include "control/lqr/lqr_law.hpp"
#include "control/model/configuration.hpp"
#include "tests/control/lqr/pendulum_model.hpp"

namespace pushsim::control {
namespace {

using namespace ::pushsim::control::testing;

LqrProblem pendulumProblem(const PendulumCase& c) {
  LqrProblem p;
  p.q0 = c.q0;
  p.contacts = {{"foot", ContactType::Flat}};
  p.load_share = Eigen::VectorXd::Ones(1);
  p.cost = LqrCost::Plain;
  p.plain.joint_position = Eigen::Vector2d(100.0, 50.0);
  p.plain.joint_velocity = Eigen::Vector2d(2.0, 1.0);
  p.R = Eigen::Vector2d(0.01, 0.02);
  p.control_period = 1e-3;
  return p;
}

TEST(LqrDesign, PendulumGainsStabiliseAndMapBackThroughTheNullSpace) {
  const PendulumCase c = pendulumCase(0.1, -0.3);
  const LqrGains g = designLqr(c.model, pendulumProblem(c));
  ASSERT_EQ(g.status, LqrStatus::Ok) << g.message;
  EXPECT_LT(g.care.residual, 1e-12);
  EXPECT_LT(g.care.max_real_eigenvalue, 0.0);
  EXPECT_LT(g.sampled_spectral_radius, 1.0);
  EXPECT_LT((g.tau0 - c.tau0).norm(), 1e-12);
  ASSERT_EQ(g.K.rows(), 2);
  ASSERT_EQ(g.K.cols(), 16);
  // K = K_m N^T: it ignores the inconsistent (foot-moving) directions
  const Eigen::MatrixXd& N = g.linearization.N;
  EXPECT_LT((g.K - g.K * N * N.transpose()).norm(), 1e-12 * g.K.norm());
  // the law at the posture gives tau0; off it, tau0 - K x with the difference() state
  LqrLawWorkspace ws(c.model);
  Eigen::VectorXd tau(2);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.model.nv);
  lqrLaw(c.model, g.K, g.tau0, c.q0, zero, c.q0, zero, ws, tau);
  EXPECT_LT((tau - g.tau0).norm(), 1e-12);
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(c.model.nv);
  dq[6] = 0.02;
  dq[3] = 0.01;  // a base rotation too: the law reads it back through the log map
  const Eigen::VectorXd q = integrate(c.model, c.q0, dq, 1.0);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(c.model.nv);
  v[7] = -0.3;
  lqrLaw(c.model, g.K, g.tau0, c.q0, zero, q, v, ws, tau);
  Eigen::VectorXd x(16);
  x << dq, v;
  EXPECT_LT((tau - (g.tau0 - g.K * x)).norm(), 1e-10);
}

TEST(LqrDesign, NonPositiveRIsAStatusNotACrash) {
  const PendulumCase c = pendulumCase(0.1, -0.3);
  LqrProblem p = pendulumProblem(c);
  p.R[1] = 0.0;
  const LqrGains g = designLqr(c.model, p);
  EXPECT_EQ(g.status, LqrStatus::CareFailed);
  EXPECT_EQ(g.care.status, CareStatus::RNotPositiveDefinite);
  EXPECT_NE(g.message.find("positive definite"), std::string::npos) << g.message;
  p.R[1] = -1.0;
  EXPECT_EQ(designLqr(c.model, p).care.status, CareStatus::RNotPositiveDefinite);
  p.R = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(designLqr(c.model, p), std::invalid_argument);
}

TEST(LqrDesign, FastModesAreCaughtByTheSampledCheck) {
  const PendulumCase c = pendulumCase(0.1, -0.3);
  LqrProblem p = pendulumProblem(c);
  p.R = Eigen::Vector2d(1e-6, 1e-6);  // cheap torque: a closed loop far beyond 1 kHz
  p.plain.joint_velocity = Eigen::Vector2d(10.0, 10.0);
  LqrGains g = designLqr(c.model, p);
  EXPECT_EQ(g.status, LqrStatus::SampledUnstable) << g.message;
  EXPECT_LT(g.care.residual, 1e-9);  // the CARE itself is fine
  EXPECT_GT(g.fastest_mode, 2000.0);
  EXPECT_GE(g.sampled_spectral_radius, 1.0);
  p.control_period = 0.0;  // a continuous-time design alone is fine
  g = designLqr(c.model, p);
  EXPECT_EQ(g.status, LqrStatus::Ok) << g.message;
  EXPECT_LT(g.care.max_real_eigenvalue, 0.0);
}

// R_jj += R_acc Phi_jj^2 charges each torque for the acceleration it causes, which slows the
// fast local loops down until the sampled law is stable again
TEST(LqrDesign, AccelerationCostMakesTheSampledLoopStable) {
  const PendulumCase c = pendulumCase(0.1, -0.3);
  LqrProblem p = pendulumProblem(c);
  p.R = Eigen::Vector2d(1e-6, 1e-6);
  p.plain.joint_velocity = Eigen::Vector2d(10.0, 10.0);
  const LqrGains fast = designLqr(c.model, p);
  ASSERT_EQ(fast.status, LqrStatus::SampledUnstable);
  p.R_acceleration = 1e-4;
  const LqrGains g = designLqr(c.model, p);
  ASSERT_EQ(g.status, LqrStatus::Ok) << g.message;
  const auto& L = g.linearization;
  for (int j = 0; j < 2; ++j) {
    const double phi = L.PhiSt(L.nv - 2 + j, j);
    EXPECT_NEAR(g.R(j, j), 1e-6 + 1e-4 * phi * phi, 1e-12 * g.R(j, j));
  }
  EXPECT_LT(g.fastest_mode, fast.fastest_mode);
  EXPECT_LT(g.sampled_spectral_radius, 1.0);
  p.R_acceleration = -1.0;
  EXPECT_THROW(designLqr(c.model, p), std::invalid_argument);
}

TEST(LqrDesign, PostureNoContactCanHoldIsInfeasible) {
  const PendulumCase c = pendulumCase(0.1, -0.3);
  LqrProblem p = pendulumProblem(c);
  p.contacts = {{"link2", ContactType::Point}};  // hanging from a point at the tip: balance
  p.load_share = Eigen::VectorXd::Ones(1);       // cannot hold the foot's torque
  const LqrGains g = designLqr(c.model, p);
  EXPECT_EQ(g.status, LqrStatus::InfeasiblePosture) << g.message;
}

}  // namespace
}  // namespace pushsim::control
