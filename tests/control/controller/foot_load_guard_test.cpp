// The foot load guard's correction is the solution of its small least-squares problem: after
// it, the contact-consistent model predicts exactly min_foot_force on each violated foot, it
// leaves satisfied feet and torques alone, and the change is the W-weighted minimum (any other
// change that meets the same constraints costs more).
#include "control/controller/foot_load_guard.hpp"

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
  FootLoadGuard guard = makeFootLoadGuard(model, "l_sole", "r_sole", true, 20.0);
  FootLoadGuardData gd{model, guard};
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  Eigen::VectorXd tau0 = computeLqrGains(contextOf(s), LqrCost::Momentum,
                                         defaultParams(lqrParamSpecs(LqrCost::Momentum), model.nj))
                             ->tau0;

  // the normal forces [N] the model predicts for tau at the posture
  Eigen::Vector2d normalForces(const Eigen::VectorXd& tau) {
    Data data(model);
    ContactData cdata(model, guard.feet);
    EXPECT_TRUE(contactDynamics(model, data, guard.feet, cdata, s.q0, v, tau));
    return {cdata.fc[2], cdata.fc[8]};
  }
  int joint(const std::string& name) const { return model.jointIndex(name); }
};

TEST(FootLoadGuard, LeavesTorquesThatLoadBothFeetUnchanged) {
  Fixture f;
  Eigen::VectorXd tau = f.tau0;
  EXPECT_EQ(applyFootLoadGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau), 0);
  EXPECT_EQ((tau - f.tau0).norm(), 0.0);
  const Eigen::Vector2d fz = f.normalForces(tau);
  EXPECT_NEAR(fz[0] + fz[1], 9.81 * 62.5, 10.0);
}

TEST(FootLoadGuard, LiftsAPulledFootToTheMinimumWithTheSmallestWeightedChange) {
  Fixture f;
  Eigen::VectorXd tau = f.tau0;
  // both hip roll joints rolling the trunk to the left: the right foot would be pulled up
  tau[f.joint("l_hip_aa")] += 120.0;
  tau[f.joint("r_hip_aa")] += 120.0;
  const Eigen::Vector2d before = f.normalForces(tau);
  ASSERT_LT(std::min(before[0], before[1]), 0.0) << before.transpose();
  const int pulled = before[0] < before[1] ? 0 : 1;
  const Eigen::VectorXd tau_cmd = tau;
  ASSERT_EQ(applyFootLoadGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau), 1);
  const Eigen::Vector2d after = f.normalForces(tau);
  EXPECT_NEAR(after[pulled], 20.0, 1e-6);
  EXPECT_GT(after[1 - pulled], 20.0);
  // optimality: dtau = W^-1 a lambda; moving along any direction that keeps a^T dtau fixed
  // raises dtau^T W dtau
  const Eigen::VectorXd dtau = tau - tau_cmd;
  const Eigen::VectorXd W = f.guard.effort_sq.cwiseInverse();
  const Eigen::VectorXd& a = f.gd.a[0];
  EXPECT_NEAR(a.dot(dtau), 20.0 - before[pulled], 1e-6 * std::abs(before[pulled]));
  const double cost = dtau.dot(W.cwiseProduct(dtau));
  for (int k = 0; k < f.model.nj; ++k) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(f.model.nj);
    d[k] = 1.0;
    d -= (a.dot(d) / a.dot(a)) * a;  // a^T d = 0
    if (d.norm() < 1e-9) continue;
    const Eigen::VectorXd other = dtau + 5.0 * d;
    EXPECT_GT(other.dot(W.cwiseProduct(other)), cost) << "joint " << k;
  }
}

TEST(FootLoadGuard, GuardsBothFeetWhenTheTorquesWouldLiftTheRobot) {
  Fixture f;
  Eigen::VectorXd tau = f.tau0;
  // knees and hips let go at once: the model's feet would be pulled up by a falling body
  for (const char* j : {"l_knee", "r_knee", "l_hip_fe", "r_hip_fe", "l_ankle_fe", "r_ankle_fe"}) {
    tau[f.joint(j)] *= -1.0;
  }
  const Eigen::Vector2d before = f.normalForces(tau);
  ASSERT_LT(before.maxCoeff(), 20.0) << before.transpose();
  ASSERT_EQ(applyFootLoadGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau), 2);
  const Eigen::Vector2d after = f.normalForces(tau);
  EXPECT_NEAR(after[0], 20.0, 1e-6);
  EXPECT_NEAR(after[1], 20.0, 1e-6);
}

TEST(FootLoadGuard, IsOffOnOneFootAndWhenDisabled) {
  const engine::Scenario& one = shippedScenario("one_foot");
  ParamValues p = defaultParams(lqrParamSpecs(LqrCost::Momentum), one.model->nj);
  EXPECT_FALSE(loadGuardFromParams(contextOf(one), p).enabled);
  const engine::Scenario& stand = shippedScenario("stand");
  EXPECT_TRUE(loadGuardFromParams(contextOf(stand), p).enabled);
  p["load_guard"].setZero();
  EXPECT_FALSE(loadGuardFromParams(contextOf(stand), p).enabled);
  Fixture f;
  f.guard.enabled = false;
  Eigen::VectorXd tau = f.tau0;
  tau[f.joint("l_hip_aa")] += 300.0;
  const Eigen::VectorXd tau_cmd = tau;
  EXPECT_EQ(applyFootLoadGuard(f.model, f.guard, f.gd, f.s.q0, f.v, tau), 0);
  EXPECT_EQ((tau - tau_cmd).norm(), 0.0);
}

}  // namespace
}  // namespace pushsim::control
