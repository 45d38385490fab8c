#include "control/lqr/contact_linearization.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "control/lqr/care.hpp"
#include "control/model/configuration.hpp"
#include "control/model/gravity_compensation.hpp"
#include "control/model/urdf_parser.hpp"
#include "tests/control/lqr/pendulum_model.hpp"

namespace pushsim::control {
namespace {

using namespace ::pushsim::control::testing;

TEST(ContactLinearization, ReducedPendulumMatchesItsAnalyticLinearization) {
  const double t1 = 0.1, t2 = -0.3;
  const PendulumCase c = pendulumCase(t1, t2);
  ASSERT_EQ(c.model.nv, 8);
  // the gravity torque of the analytic model
  const double g1 = -kG * ((kM1 * kC1 + kM2 * kL1) * std::sin(t1) + kM2 * kC2 * std::sin(t1 + t2));
  const double g2 = -kG * kM2 * kC2 * std::sin(t1 + t2);
  EXPECT_NEAR(c.tau0[0], g1, 1e-10);
  EXPECT_NEAR(c.tau0[1], g2, 1e-10);

  const ContactLinearization lin = linearizeContactDynamics(c.model, c.contacts, c.q0, c.tau0);
  ASSERT_TRUE(lin.ok) << lin.message;
  EXPECT_EQ(lin.rank, 6);
  ASSERT_EQ(lin.A_m.rows(), 4);
  ASSERT_EQ(lin.B_m.cols(), 2);
  EXPECT_LT(lin.qdd0.norm(), 1e-10);
  // N is orthonormal and spans consistent states only
  EXPECT_LT((lin.N.transpose() * lin.N - Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-13);
  EXPECT_LT((lin.Jc * lin.N.topRows(8)).norm(), 1e-13);

  const Eigen::Matrix2d Minv = pendulumMass(t2).inverse();
  Eigen::Matrix4d A_j = Eigen::Matrix4d::Zero();
  A_j.topRightCorner<2, 2>().setIdentity();
  A_j.bottomLeftCorner<2, 2>() = -Minv * pendulumPotentialHessian(t1, t2);
  Eigen::Matrix<double, 4, 2> B_j = Eigen::Matrix<double, 4, 2>::Zero();
  B_j.bottomRows<2>() = Minv;

  // reduced coordinates x_m -> joint coordinates x_j = T N x_m (invertible on this system)
  const Eigen::MatrixXd TN = jointSelection(8) * lin.N;
  const Eigen::MatrixXd A_from_m = TN * lin.A_m * TN.inverse();
  const Eigen::MatrixXd B_from_m = TN * lin.B_m;
  EXPECT_LT((A_from_m - A_j).norm(), 1e-7 * A_j.norm()) << A_from_m << "\n\n" << A_j;
  EXPECT_LT((B_from_m - B_j).norm(), 1e-10 * B_j.norm()) << B_from_m << "\n\n" << B_j;

  // and so the LQR of the reduced system is the LQR of the analytic one: K_m = K_j T N
  const Eigen::Matrix4d Q_j = Eigen::Vector4d(100.0, 50.0, 2.0, 1.0).asDiagonal();
  const Eigen::Matrix2d R = Eigen::Vector2d(0.01, 0.02).asDiagonal();
  const CareResult analytic = solveCare(A_j, B_j, Q_j, R);
  const CareResult reduced = solveCare(lin.A_m, lin.B_m, TN.transpose() * Q_j * TN, R);
  ASSERT_EQ(analytic.status, CareStatus::Ok);
  ASSERT_EQ(reduced.status, CareStatus::Ok) << reduced.message;
  EXPECT_LT((reduced.K - analytic.K * TN).norm(), 1e-6 * analytic.K.norm());
}

TEST(ContactLinearization, UnreducedSystemHasSpuriousFootModesTheReductionRemoves) {
  const PendulumCase c = pendulumCase(0.2, 0.1);
  const ContactLinearization lin = linearizeContactDynamics(c.model, c.contacts, c.q0, c.tau0);
  ASSERT_TRUE(lin.ok);
  // the contacts hold in the linearization: no torque moves a foot, and no posture
  // perturbation accelerates it (Jc Gamma = -dJc/dq qdd0 = 0 when the posture is held)
  EXPECT_LT((lin.Jc * lin.PhiSt).norm(), 1e-12);
  EXPECT_LT((lin.Jc * lin.Gamma).norm(), 1e-6);
  // the full A is a double integrator in the six foot directions (rank defect), the reduced
  // one is not: it has exactly the pendulum's 4 modes
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(lin.A_m).rank(), 4);
  EXPECT_LT(Eigen::FullPivLU<Eigen::MatrixXd>(lin.A).rank(), 16);
}

TEST(ContactLinearization, RejectsBadInput) {
  const PendulumCase c = pendulumCase(0.0, 0.0);
  EXPECT_THROW(linearizeContactDynamics(c.model, c.contacts, c.q0.head(5), c.tau0),
               std::invalid_argument);
  ContactLinearizationDef def;
  def.fd_step = 0.0;
  EXPECT_THROW(linearizeContactDynamics(c.model, c.contacts, c.q0, c.tau0, def),
               std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
