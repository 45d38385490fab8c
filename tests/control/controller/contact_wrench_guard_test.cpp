// The contact wrench guard's correction is the solution of its QP: afterwards the model
// predicts that both feet push with at least min_foot_force, keep their CoP inside the
// shrunk soles and their tangential force and yaw moment inside the friction limits, the
// active rows hold with equality, the change satisfies the QP's optimality
// conditions, and torques that already meet every row pass unchanged.
#include "control/controller/contact_wrench_guard.hpp"

#include <gtest/gtest.h>

#include "control/controller/lqr_params.hpp"
#include "tests/control/controller/lqr_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::contextOf;
using testing::shippedScenario;

struct Fixture {
  const engine::Scenario& s = shippedScenario("stand");
  const Model& model = *s.model;
  ContactWrenchGuard guard =
      makeContactWrenchGuard(model, s.q0, {"l_sole", "r_sole"}, true, {50.0, 0.01, 0.1, 0.01});
  ContactWrenchGuardData gd{model, guard};
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  Eigen::VectorXd tau0 = computeLqrGains(contextOf(s), LqrCost::Momentum,
                                         defaultParams(lqrParamSpecs(LqrCost::Momentum), model.nj))
                             ->tau0;

  // the stacked sole wrenches the model predicts for tau at the posture, at rest
  Eigen::VectorXd wrenches(const Eigen::VectorXd& tau) {
    Data data(model);
    ContactData cdata(model, guard.feet);
    EXPECT_TRUE(contactDynamics(model, data, guard.feet, cdata, s.q0, v, tau));
    return cdata.fc;
  }
  // slack of every guard row (>= 0 wanted) [N]
  Eigen::VectorXd slack(const Eigen::VectorXd& tau) { return guard.C * wrenches(tau) - guard.d; }
  int joint(const std::string& name) const { return model.jointIndex(name); }
};

TEST(ContactWrenchGuard, LeavesTorquesTheFeetCanTransmitUnchanged) {
  Fixture f;
  Eigen::VectorXd tau = f.tau0;
  EXPECT_EQ(applyContactWrenchGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau),
            WrenchGuardOutcome::Satisfied);
  EXPECT_EQ((tau - f.tau0).norm(), 0.0);
  const Eigen::VectorXd w = f.wrenches(tau);
  EXPECT_NEAR(w[2] + w[8], 9.81 * 62.5, 10.0);
  EXPECT_GT(f.slack(tau).minCoeff(), 0.0);
}

class ContactWrenchGuardMetric : public ::testing::TestWithParam<double> {};

// the corrected torques
Eigen::VectorXd expectOptimalCorrection(Fixture& f, const Eigen::VectorXd& tau_cmd) {
  Eigen::VectorXd tau = tau_cmd;
  EXPECT_LT(f.slack(tau_cmd).minCoeff(), -1.0) << "the test torques must violate a row";
  EXPECT_EQ(applyContactWrenchGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau),
            WrenchGuardOutcome::Corrected);
  const Eigen::VectorXd slack = f.slack(tau);
  EXPECT_GT(slack.minCoeff(), -1e-6) << slack.transpose();
  // KKT of min 1/2 y^T H y s.t. C_in y >= d_in, y = E^-1 dtau: H y = C_in^T lambda,
  // lambda >= 0, lambda_i > 0 only on rows that hold with equality (H = I: the effort metric)
  const Eigen::VectorXd y = (tau - tau_cmd).cwiseQuotient(f.guard.effort);
  const Eigen::VectorXd& lambda = f.gd.result.y_in;
  EXPECT_GE(lambda.minCoeff(), 0.0);
  const Eigen::VectorXd Hy = f.gd.qp.H * y;
  EXPECT_LT((Hy - f.gd.qp.C_in.transpose() * lambda).norm(), 1e-9 * (1.0 + Hy.norm()));
  int active = 0;
  for (Eigen::Index i = 0; i < slack.size(); ++i) {
    if (lambda[i] > 1e-12) {
      EXPECT_NEAR(slack[i], 0.0, 1e-6) << "row " << i;
      ++active;
    }
  }
  EXPECT_GE(active, 1);
  return tau;
}

TEST_P(ContactWrenchGuardMetric, StopsTheTorquesFromPullingAFootUp) {
  Fixture f;
  f.guard.acceleration_metric_regularization = GetParam();
  Eigen::VectorXd tau = f.tau0;
  // both hip roll joints rolling the trunk to the left: the right foot would be pulled up
  tau[f.joint("l_hip_aa")] += 120.0;
  tau[f.joint("r_hip_aa")] += 120.0;
  const Eigen::VectorXd before = f.wrenches(tau);
  ASSERT_LT(std::min(before[2], before[8]), 0.0);
  expectOptimalCorrection(f, tau);
}

TEST_P(ContactWrenchGuardMetric, KeepsTheCentreOfPressureInsideTheSole) {
  Fixture f;
  f.guard.acceleration_metric_regularization = GetParam();
  Eigen::VectorXd tau = f.tau0;
  tau[f.joint("l_ankle_fe")] += 90.0;  // rolls the left foot onto its toes or heel
  expectOptimalCorrection(f, tau);
}

TEST_P(ContactWrenchGuardMetric, KeepsTheFeetFromSlidingAndTwisting) {
  Fixture f;
  f.guard.acceleration_metric_regularization = GetParam();
  // the hips rolling the legs apart: the feet are pushed outwards along y
  Eigen::VectorXd tau = f.tau0;
  tau[f.joint("l_hip_aa")] += 200.0;
  tau[f.joint("r_hip_aa")] -= 200.0;
  Eigen::VectorXd w = f.wrenches(tau);
  const double mu = f.guard.limits.friction;
  ASSERT_GT(std::abs(w[1]), 2.0 * mu * w[2]) << "the test torques must ask for sliding";
  w = f.wrenches(expectOptimalCorrection(f, tau));
  for (int foot : {0, 6}) {
    EXPECT_LE(std::abs(w[foot + 0]), mu * w[foot + 2] + 1e-6);
    EXPECT_LE(std::abs(w[foot + 1]), mu * w[foot + 2] + 1e-6);
  }
  // the ankles turning the soles about the vertical: a yaw moment on both
  tau = f.tau0;
  tau[f.joint("l_ankle_rot")] += 20.0;
  tau[f.joint("r_ankle_rot")] -= 20.0;
  w = f.wrenches(tau);
  const double rho = f.guard.limits.torsion;
  ASSERT_GT(std::abs(w[5]), 2.0 * rho * w[2]) << "the test torques must ask for twisting";
  w = f.wrenches(expectOptimalCorrection(f, tau));
  for (int foot : {0, 6}) EXPECT_LE(std::abs(w[foot + 5]), rho * w[foot + 2] + 1e-6);
}

// 0: the effort metric; 0.003: the acceleration metric with the default regularization
INSTANTIATE_TEST_SUITE_P(EffortAndAcceleration, ContactWrenchGuardMetric, ::testing::Values(0.0, 0.003));

// the acceleration metric's Hessian is E S Phi_c S^T E / s + eps I, Phi_c from an explicit
// M^-1; the correction it finds changes the joint accelerations (inertia-weighted) less than
// the effort metric's correction of the same torques does
TEST(ContactWrenchGuard, AccelerationMetricIsTheConstrainedInverseInertiaAndChangesTheMotionLess) {
  Fixture f;
  const Model& model = f.model;
  const int nj = model.nj;
  Eigen::VectorXd tau_cmd = f.tau0;
  tau_cmd[f.joint("l_hip_aa")] += 120.0;
  tau_cmd[f.joint("r_hip_aa")] += 120.0;
  Eigen::VectorXd tau_effort = tau_cmd;
  ASSERT_EQ(applyContactWrenchGuard(model, f.guard, f.gd, f.s.q0, f.v, tau_effort), WrenchGuardOutcome::Corrected);
  EXPECT_EQ((f.gd.qp.H - Eigen::MatrixXd::Identity(nj, nj)).norm(), 0.0);
  f.guard.acceleration_metric_regularization = 0.003;
  Eigen::VectorXd tau_accel = tau_cmd;
  ASSERT_EQ(applyContactWrenchGuard(model, f.guard, f.gd, f.s.q0, f.v, tau_accel), WrenchGuardOutcome::Corrected);

  Data data(model);
  ContactData cdata(model, f.guard.feet);
  ASSERT_TRUE(contactDynamics(model, data, f.guard.feet, cdata, f.s.q0, f.v, tau_cmd));
  const Eigen::MatrixXd M = data.M;
  const Eigen::MatrixXd Minv = M.inverse();
  const Eigen::MatrixXd& Jc = cdata.Jc;
  const Eigen::MatrixXd Phi = Minv - Minv * Jc.transpose() * (Jc * Minv * Jc.transpose()).inverse() * Jc * Minv;
  const Eigen::MatrixXd E = f.guard.effort.asDiagonal();
  Eigen::MatrixXd H = E * Phi.bottomRightCorner(nj, nj) * E;
  H /= H.trace() / nj;
  H += 0.003 * Eigen::MatrixXd::Identity(nj, nj);
  EXPECT_LT((f.gd.qp.H - H).norm(), 1e-9 * H.norm());

  // |dqdd|_M^2 = dtau^T S Phi_c M Phi_c S^T dtau = dtau^T S Phi_c S^T dtau
  auto motion = [&](const Eigen::VectorXd& tau) {
    const Eigen::VectorXd d = tau - tau_cmd;
    return d.dot(Phi.bottomRightCorner(nj, nj) * d);
  };
  EXPECT_LT(motion(tau_accel), motion(tau_effort));
  // both meet every row
  EXPECT_GT(f.slack(tau_accel).minCoeff(), -1e-6);
  EXPECT_GT(f.slack(tau_effort).minCoeff(), -1e-6);
}

TEST(ContactWrenchGuard, IsOnlyOnInDoubleSupportAndRejectsAMarginThatLeavesNoSole) {
  const engine::Scenario& one = shippedScenario("one_foot");
  ParamValues p = defaultParams(lqrParamSpecs(LqrCost::Momentum), one.model->nj);
  EXPECT_FALSE(wrenchGuardFromParams(contextOf(one), p).enabled);
  const engine::Scenario& stand = shippedScenario("stand");
  EXPECT_TRUE(wrenchGuardFromParams(contextOf(stand), p).enabled);
  EXPECT_EQ(wrenchGuardFromParams(contextOf(stand), p).acceleration_metric_regularization,
            p.at("wrench_guard_regularization")[0]);
  p["wrench_guard_metric"].setZero();
  EXPECT_EQ(wrenchGuardFromParams(contextOf(stand), p).acceleration_metric_regularization, 0.0);
  p["wrench_guard_metric"].setOnes();
  p["wrench_guard"].setZero();
  EXPECT_FALSE(wrenchGuardFromParams(contextOf(stand), p).enabled);
  p["wrench_guard"].setOnes();
  p["cop_guard"].setZero();
  EXPECT_FALSE(wrenchGuardFromParams(contextOf(stand), p).enabled);
  Fixture f;
  f.guard.enabled = false;
  Eigen::VectorXd tau = f.tau0;
  tau[f.joint("l_hip_aa")] += 300.0;
  const Eigen::VectorXd tau_cmd = tau;
  EXPECT_EQ(applyContactWrenchGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau), WrenchGuardOutcome::Off);
  EXPECT_EQ((tau - tau_cmd).norm(), 0.0);
  try {
    makeContactWrenchGuard(*stand.model, stand.q0, {"l_sole"}, true, {50.0, 0.06, 0.1, 0.01});
    ADD_FAILURE() << "a 6 cm margin leaves nothing of a 10 cm wide sole";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("l_sole"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeContactWrenchGuard(*stand.model, stand.q0, {"l_sole"}, true, {50.0, 0.01, 0.0, 0.01}),
               std::invalid_argument);
  EXPECT_THROW(makeContactWrenchGuard(*stand.model, stand.q0, {"l_sole"}, true, {50.0, 0.01, 0.1, -0.01}),
               std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
