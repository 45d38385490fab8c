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

// the corrected torques
Eigen::VectorXd expectOptimalCorrection(Fixture& f, const Eigen::VectorXd& tau_cmd) {
  Eigen::VectorXd tau = tau_cmd;
  EXPECT_LT(f.slack(tau_cmd).minCoeff(), -1.0) << "the test torques must violate a row";
  EXPECT_EQ(applyContactWrenchGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau),
            WrenchGuardOutcome::Corrected);
  const Eigen::VectorXd slack = f.slack(tau);
  EXPECT_GT(slack.minCoeff(), -1e-6) << slack.transpose();
  // KKT of min 1/2 |y|^2 s.t. C_in y >= d_in, y = E^-1 dtau: y = C_in^T lambda, lambda >= 0,
  // lambda_i > 0 only on rows that hold with equality
  const Eigen::VectorXd y = (tau - tau_cmd).cwiseQuotient(f.guard.effort);
  const Eigen::VectorXd& lambda = f.gd.result.y_in;
  EXPECT_GE(lambda.minCoeff(), 0.0);
  EXPECT_LT((y - f.gd.qp.C_in.transpose() * lambda).norm(), 1e-9 * (1.0 + y.norm()));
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

TEST(ContactWrenchGuard, StopsTheTorquesFromPullingAFootUp) {
  Fixture f;
  Eigen::VectorXd tau = f.tau0;
  // both hip roll joints rolling the trunk to the left: the right foot would be pulled up
  tau[f.joint("l_hip_aa")] += 120.0;
  tau[f.joint("r_hip_aa")] += 120.0;
  const Eigen::VectorXd before = f.wrenches(tau);
  ASSERT_LT(std::min(before[2], before[8]), 0.0);
  expectOptimalCorrection(f, tau);
}

TEST(ContactWrenchGuard, KeepsTheCentreOfPressureInsideTheSole) {
  Fixture f;
  Eigen::VectorXd tau = f.tau0;
  tau[f.joint("l_ankle_fe")] += 90.0;  // rolls the left foot onto its toes or heel
  expectOptimalCorrection(f, tau);
}

TEST(ContactWrenchGuard, KeepsTheFeetFromSlidingAndTwisting) {
  Fixture f;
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

TEST(ContactWrenchGuard, IsOnlyOnInDoubleSupportAndRejectsAMarginThatLeavesNoSole) {
  const engine::Scenario& one = shippedScenario("one_foot");
  ParamValues p = defaultParams(lqrParamSpecs(LqrCost::Momentum), one.model->nj);
  EXPECT_FALSE(wrenchGuardFromParams(contextOf(one), p).enabled);
  const engine::Scenario& stand = shippedScenario("stand");
  EXPECT_TRUE(wrenchGuardFromParams(contextOf(stand), p).enabled);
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
