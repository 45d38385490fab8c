// PD-diag in the linearized, contact-consistent model of its LQR design: why the diagonal of
// the LQR gains with the LQR's constant tau0 cannot stand, and why the same diagonal with the
// gravity compensation of the measured state can (docs/lqr.md, "PD-diag").
#include "control/controller/pd_diag_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "control/controller/support_contacts.hpp"
#include "control/lqr/sampled_closed_loop.hpp"
#include "control/model/configuration.hpp"
#include "control/model/gravity_compensation.hpp"
#include "tests/control/controller/lqr_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::contextOf;
using testing::shippedScenario;

// the PD as a full-state gain (nj x 2 nv): kp on the joint angles, kd on the joint rates
Eigen::MatrixXd diagonalGain(const Model& model, const PdDiagGains& pd) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(model.nj, 2 * model.nv);
  for (int j = 0; j < model.nj; ++j) {
    K(j, 6 + j) = pd.kp[j];
    K(j, model.nv + 6 + j) = pd.kd[j];
  }
  return K;
}

// d tau_g / d xi along the contact-consistent directions N_c of the design: the gravity
// compensation of the state, linearized (central differences)
Eigen::MatrixXd gravityCompensationJacobian(const ControllerContext& ctx, const ParamValues& p,
                                            const Eigen::MatrixXd& N_c) {
  const Model& model = *ctx.model;
  std::vector<ContactDef> defs;
  Eigen::VectorXd share;
  supportContacts(ctx, p.at("left_load_share")[0], defs, share);
  const ContactSet set = makeContactSet(model, defs);
  Data data(model);
  ContactData cdata(model, set);
  Eigen::MatrixXd G(model.nj, N_c.cols());
  Eigen::VectorXd q_plus(model.nq), q_minus(model.nq), tau_plus(model.nj);
  const double h = 1e-6;
  for (Eigen::Index c = 0; c < N_c.cols(); ++c) {
    integrate(model, ctx.q_ref, N_c.col(c), h, q_plus);
    integrate(model, ctx.q_ref, N_c.col(c), -h, q_minus);
    EXPECT_TRUE(gravityCompensation(model, data, set, cdata, q_plus, share).feasible);
    tau_plus = cdata.tau0;
    EXPECT_TRUE(gravityCompensation(model, data, set, cdata, q_minus, share).feasible);
    G.col(c) = (tau_plus - cdata.tau0) / (2.0 * h);
  }
  return G;
}

double maxRealPart(const Eigen::MatrixXd& A) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().real().maxCoeff();
}

// Standing (double support, `stand`) and on the left foot (`one_foot_left`): the clipped
// diagonal with the LQR's constant tau0 has a real unstable mode (+2.79 and +2.83 1/s: in
// double support the pelvis pitching forward on the hips, which is how and when pd_diag fell in
// Bullet, the tilt growing 2.79x per second). None of the diagonal entries is negative, so the
// clip is not it; the same diagonal with tau_g of the state is stable, in continuous time and
// sampled at the control period.
TEST(PdDiag, TheDiagonalNeedsTheGravityCompensationOfTheState) {
  for (const char* which : {"stand", "one_foot"}) {
    const engine::Scenario& s = shippedScenario(which);
    const Model& model = *s.model;
    const ControllerContext ctx = contextOf(s);
    const auto g = computeLqrGains(ctx, LqrCost::Momentum, s.controller.params);
    ASSERT_EQ(g->status, LqrStatus::Ok) << g->message;
    const PdDiagGains pd = pdDiagGains(model, *g);
    for (int j = 0; j < model.nj; ++j) {
      EXPECT_GT(g->K(j, 6 + j), 0.0) << which << " " << model.joint_names[j];
      EXPECT_GT(g->K(j, model.nv + 6 + j), 0.0) << which << " " << model.joint_names[j];
    }
    const ContactLinearization& L = g->linearization;
    const Eigen::MatrixXd K_m = diagonalGain(model, pd) * L.N;  // on the reduced state
    // tau = tau0 - K x: the constant feed-forward
    EXPECT_GT(maxRealPart(L.A_m - L.B_m * K_m), 2.0) << which;
    // tau = tau_g(q) - K x: u = (G - K_q) xi_q - K_v xi_v
    const Eigen::Index r = L.N.cols() / 2;
    Eigen::MatrixXd K_g = K_m;
    K_g.leftCols(r) -= gravityCompensationJacobian(ctx, s.controller.params, L.N.topLeftCorner(model.nv, r));
    EXPECT_LT(maxRealPart(L.A_m - L.B_m * K_g), -0.1) << which;
    EXPECT_LT(sampledDominantMode(L.A_m, L.B_m, K_g, ctx.dt).spectral_radius, 1.0) << which;
  }
}

// the step applies tau_g of the measured configuration plus the diagonal PD (guards off: the
// test feeds no foot readings)
TEST(PdDiag, StepAddsTheDiagonalPdToTheGravityCompensationOfTheMeasuredState) {
  const engine::Scenario& s = shippedScenario("stand");
  const Model& model = *s.model;
  ParamValues p = s.controller.params;
  p["cop_guard"].setZero();
  const ControllerContext ctx = contextOf(s);
  PdDiagController pd(ctx, p);
  Sensors sensors;
  sensors.q = s.q0;
  sensors.q[7 + 3] += 0.05;  // l_knee
  sensors.v = Eigen::VectorXd::Zero(model.nv);
  Command cmd;
  cmd.tau.resize(model.nj);
  pd.step(sensors, cmd);

  std::vector<ContactDef> defs;
  Eigen::VectorXd share;
  supportContacts(ctx, p.at("left_load_share")[0], defs, share);
  const ContactSet set = makeContactSet(model, defs);
  Data data(model);
  ContactData cdata(model, set);
  ASSERT_TRUE(gravityCompensation(model, data, set, cdata, sensors.q, share).feasible);
  Eigen::VectorXd expect = cdata.tau0;
  expect[3] -= pd.gains().kp[3] * 0.05;
  EXPECT_LT((cmd.tau - expect).norm(), 1e-9);
  // not the LQR's tau0 of the reference: the bent knee needs more
  EXPECT_GT((cdata.tau0 - pd.gains().tau0).norm(), 1.0);
  const Telemetry& t = pd.telemetry();
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    if (t.names[i] == "gravity_compensation_fallback") {
      EXPECT_EQ(t.values[static_cast<Eigen::Index>(i)], 0.0);
    }
  }
}

// the GUI's heatmap shows the gains in use: PD-diag's are its diagonal as a full-state K,
// joints only, and a parameter change replaces the matrix (a new address, GainsInUse)
TEST(PdDiag, GainsInUseAreTheDiagonalAsAStateFeedbackMatrix) {
  const engine::Scenario& s = shippedScenario("stand");
  const Model& model = *s.model;
  const ControllerContext ctx = contextOf(s);
  PdDiagController pd(ctx, s.controller.params);
  const GainsInUse in_use = pd.gainsInUse();
  ASSERT_NE(in_use.K, nullptr);
  EXPECT_EQ(in_use.label, "PD diagonal");
  const Eigen::MatrixXd K = *in_use.K;  // a copy: the update frees the matrix in use
  ASSERT_EQ(K.rows(), model.nj);
  ASSERT_EQ(K.cols(), 2 * model.nv);
  EXPECT_EQ(K, diagonalGain(model, pd.gains()));
  // the base columns are zero, each joint's row has its kp and kd alone
  EXPECT_EQ(K.leftCols(6).norm(), 0.0);
  EXPECT_EQ(K.middleCols(model.nv, 6).norm(), 0.0);
  for (int j = 0; j < model.nj; ++j) {
    EXPECT_GT(K(j, 6 + j), 0.0) << model.joint_names[j];
    EXPECT_EQ(K.row(j).cwiseAbs().sum(), pd.gains().kp[j] + pd.gains().kd[j]) << model.joint_names[j];
  }
  // the LQR's own diagonal
  const auto lqr = computeLqrGains(ctx, LqrCost::Momentum, s.controller.params);
  EXPECT_EQ(K(3, 6 + 3), std::max(0.0, lqr->K(3, 6 + 3)));

  ParamValues p = s.controller.params;
  p["R"] *= 2.0;
  pd.prepareParams(p)(pd);
  const GainsInUse after = pd.gainsInUse();
  ASSERT_NE(after.K, nullptr);
  EXPECT_NE(after.K, in_use.K) << "a change gives a new matrix";
  EXPECT_EQ(*after.K, diagonalGain(model, pd.gains()));
  EXPECT_GT((*after.K - K).norm(), 1e-6) << "a costlier torque gives other gains";
  EXPECT_EQ(pdDiagGainMatrix(model, pd.gains()), *after.K);
}

}  // namespace
}  // namespace pushsim::control
