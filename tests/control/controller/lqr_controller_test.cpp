#include "control/controller/lqr_controller.hpp"

#include <gtest/gtest.h>

#include "control/actuator/torque_loop_presets.hpp"
#include "control/controller/controller_registry.hpp"
#include "control/controller/pd_diag_controller.hpp"
#include "control/model/configuration.hpp"
#include "control/model/contact.hpp"
#include "tests/control/controller/lqr_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::contextOf;
using testing::shippedScenario;

ParamValues defaults(LqrCost cost, const Model& model) {
  return defaultParams(lqrParamSpecs(cost), model.nj);
}

// the scenario's parameters with the CoP guard off: the tests of the linear law do not feed
// foot readings, and with no normal force the guard would clamp the ankles to the foot weight
ParamValues withoutGuard(const engine::Scenario& s) {
  ParamValues p = s.controller.params;
  p["cop_guard"].setZero();
  return p;
}

TEST(LqrController, RegistryKnowsTheThreeTypesWithValidDefaults) {
  for (const char* name : {"lqr", "lqr_momentum", "pd_diag"}) {
    const ControllerType* t = findControllerType(name);
    ASSERT_NE(t, nullptr) << name;
    const std::vector<ParamSpec> specs = t->params();
    EXPECT_NE(findParam(specs, "R"), nullptr);
    EXPECT_NO_THROW(validateParams(specs, defaultParams(specs, 31), 31));
    for (const ParamSpec& s : specs) EXPECT_FALSE(s.help.empty()) << s.key;
  }
  EXPECT_NE(findParam(lqrParamSpecs(LqrCost::Momentum), "Q_com"), nullptr);
  EXPECT_NE(findParam(lqrParamSpecs(LqrCost::Plain), "Q_base_position"), nullptr);
}

// both costs, both support kinds: the design succeeds with a tiny CARE residual, a stable
// continuous and sampled closed loop, and the reduced dimension 2 (nv - m)
TEST(LqrController, GainsForDoubleAndSingleSupportAreStableAndAccurate) {
  for (const char* which : {"stand", "one_foot"}) {
    const engine::Scenario& s = shippedScenario(which);
    const Model& model = *s.model;
    const int m = s.left_support && s.right_support ? 12 : 6;
    for (LqrCost cost : {LqrCost::Plain, LqrCost::Momentum}) {
      const auto g = computeLqrGains(contextOf(s), cost, defaults(cost, model));
      ASSERT_EQ(g->status, LqrStatus::Ok) << which << ": " << g->message;
      EXPECT_EQ(g->linearization.A_m.rows(), 2 * (model.nv - m)) << which;
      EXPECT_LT(g->care.residual, 1e-9) << which;
      EXPECT_LT(g->care.max_real_eigenvalue, 0.0) << which;
      EXPECT_LT(g->sampled_spectral_radius, 1.0) << which;
      EXPECT_LT(g->linearization.qdd0.norm(), 1e-9) << which;
      // the linearized contacts hold: torques never accelerate a sole
      EXPECT_LT((g->linearization.Jc * g->linearization.PhiSt).norm(), 1e-9) << which;
      // and the controller with its CoP guard builds for the posture (a one-foot posture
      // tilts the ankle axes against the sole)
      const LqrController c(contextOf(s), cost, defaults(cost, model));
      EXPECT_EQ(c.copGuard().feet.size(), m / 6u) << which;
    }
  }
}

// the sampled check runs through the context's joint sensing: the robot's filters and finite
// differences make the default gains unstable (docs/lqr.md), which the design reports instead
// of letting the robot fall; a larger R_acc passes
TEST(LqrController, TheSampledCheckRunsThroughTheJointSensing) {
  const engine::Scenario& s = shippedScenario("stand");
  ControllerContext ctx = contextOf(s);
  ctx.joint_sensing = JointSensingDef{};  // the robot's sensing
  ParamValues p = defaults(LqrCost::Momentum, *s.model);
  try {
    const LqrController c(ctx, LqrCost::Momentum, p);
    ADD_FAILURE() << "the default R_acc must fail through the robot's sensing";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sampled_unstable"), std::string::npos) << what;
    EXPECT_NE(what.find("sensing"), std::string::npos) << what;
    EXPECT_NE(what.find(" Hz mode"), std::string::npos) << what;
  }
  // the same gains pass the check of the ideal sensing
  EXPECT_LT(computeLqrGains(contextOf(s), LqrCost::Momentum, p)->sampled_spectral_radius, 1.0);
  p["R_acc"].setConstant(2e-4);
  const auto g = computeLqrGains(ctx, LqrCost::Momentum, p);
  ASSERT_EQ(g->status, LqrStatus::Ok) << g->message;
  EXPECT_LT(g->sampled_spectral_radius, 1.0);
}

// at the posture the controller outputs tau0, which holds the posture (qdd = 0 with the
// contacts); off it, tau0 - K x
TEST(LqrController, StepIsTheLinearLawAboutTheHeldPosture) {
  const engine::Scenario& s = shippedScenario("stand");
  const Model& model = *s.model;
  LqrController c(contextOf(s), LqrCost::Momentum, withoutGuard(s));
  EXPECT_EQ(c.type(), "lqr_momentum");
  Sensors sensors;
  sensors.q = s.q0;
  sensors.v = Eigen::VectorXd::Zero(model.nv);
  Command cmd;
  cmd.tau.resize(model.nj);
  c.step(sensors, cmd);
  EXPECT_LT((cmd.tau - c.gains().tau0).norm(), 1e-12);
  const ContactSet feet = makeContactSet(model, {{"l_sole", ContactType::Flat}, {"r_sole", ContactType::Flat}});
  Data data(model);
  ContactData cdata(model, feet);
  ASSERT_TRUE(contactDynamics(model, data, feet, cdata, s.q0, sensors.v, cmd.tau));
  EXPECT_LT(cdata.qdd.norm(), 1e-9);
  // half the weight on each foot
  EXPECT_NEAR(cdata.fc[2], cdata.fc[8], 1e-6 * cdata.fc[2]);

  Eigen::VectorXd dq = Eigen::VectorXd::Zero(model.nv);
  dq[6 + 3] = 0.03;   // left knee
  dq[4] = -0.02;      // base pitch
  sensors.q = integrate(model, s.q0, dq, 1.0);
  sensors.v.setZero();
  sensors.v[6 + 15] = 0.2;  // torso_aa rate
  c.step(sensors, cmd);
  Eigen::VectorXd x(2 * model.nv);
  x << dq, sensors.v;
  EXPECT_LT((cmd.tau - (c.gains().tau0 - c.gains().K * x)).norm(), 1e-9);
  EXPECT_NEAR(c.telemetry().values[0], dq.norm(), 1e-12);
}

// the controller tracks the scripted reference: the error is taken from q_ref(t), v_ref(t)
TEST(LqrController, TracksTheMovingReferenceOfScriptedMotions) {
  const engine::Scenario& s = shippedScenario("sagittal");
  const Model& model = *s.model;
  ASSERT_EQ(s.motions.size(), 1u);
  LqrController c(contextOf(s), LqrCost::Momentum, withoutGuard(s));
  Sensors sensors;
  sensors.t = 1.9;
  sensors.q = s.q0;
  sensors.v = Eigen::VectorXd::Zero(model.nv);
  Command cmd;
  cmd.tau.resize(model.nj);
  c.step(sensors, cmd);
  Eigen::VectorXd q_ref(model.nq), v_ref(model.nv);
  referenceAt(model, s.motions, s.q0, sensors.t, q_ref, v_ref);
  ASSERT_GT(std::abs(q_ref[7 + s.motions[0].joint] - s.q0[7 + s.motions[0].joint]), 0.01);
  Eigen::VectorXd x(2 * model.nv);
  x << difference(model, q_ref, sensors.q), -v_ref;
  EXPECT_LT((cmd.tau - (c.gains().tau0 - c.gains().K * x)).norm(), 1e-9);
}

// live tuning: prepareParams designs new gains without touching the running controller,
// the update installs them; bad parameters and failed designs throw before anything changes
TEST(LqrController, PrepareParamsSwapsGainsOnlyWhenApplied) {
  const engine::Scenario& s = shippedScenario("stand");
  const Model& model = *s.model;
  LqrController c(contextOf(s), LqrCost::Momentum, s.controller.params);
  const Eigen::MatrixXd K_before = c.gains().K;
  ParamValues p = s.controller.params;
  p["Q_com"] *= 4.0;
  const Controller::ParamUpdate update = c.prepareParams(p);
  EXPECT_EQ((c.gains().K - K_before).norm(), 0.0);
  update(c);
  EXPECT_GT((c.gains().K - K_before).norm(), 1.0);
  const auto expected = computeLqrGains(contextOf(s), LqrCost::Momentum, p);
  EXPECT_LT((c.gains().K - expected->K).norm(), 1e-9 * expected->K.norm());
  Sensors sensors;
  sensors.q = s.q0;
  sensors.v = Eigen::VectorXd::Zero(model.nv);
  Command cmd;
  cmd.tau.resize(model.nj);
  c.step(sensors, cmd);
  EXPECT_EQ(c.telemetry().values[3], 1.0);  // lqr_gain_updates

  ParamValues bad = p;
  bad["R"][0] = -1.0;
  EXPECT_THROW(c.prepareParams(bad), std::invalid_argument);
  bad = p;
  bad.erase("Q_com");
  EXPECT_THROW(c.prepareParams(bad), std::invalid_argument);
  EXPECT_LT((c.gains().K - expected->K).norm(), 1e-9 * expected->K.norm());
}

// live tuning of one-foot recovery: switched on while running; a change while on one foot
// keeps the phase (new gains); switched off on one foot, back to double support at once
TEST(LqrController, LiveTuningSwitchesOneFootRecoveryOnAndOff) {
  const engine::Scenario& s = shippedScenario("stand");
  const Model& model = *s.model;
  ParamValues p = s.controller.params;
  ASSERT_EQ(p.at("one_foot_recovery")[0], 0.0);
  LqrController c(contextOf(s), LqrCost::Momentum, p);
  EXPECT_EQ(c.oneFootRecovery(), nullptr);
  p["one_foot_recovery"][0] = 1.0;
  c.prepareParams(p)(c);
  ASSERT_NE(c.oneFootRecovery(), nullptr);
  Sensors sensors;
  sensors.q = s.q0;
  sensors.v = Eigen::VectorXd::Zero(model.nv);
  sensors.v[1] = -0.5;  // moving right: the lateral DCM is 0.14 m out
  sensors.left_foot_normal_force = 0.0;
  sensors.right_foot_normal_force = 600.0;
  Command cmd;
  cmd.tau.resize(model.nj);
  c.step(sensors, cmd);
  ASSERT_EQ(c.supportState().phase, SupportPhase::OneFoot);
  EXPECT_EQ(c.supportState().stance, Stance::Right);
  EXPECT_EQ(c.telemetry().state, "one foot");
  const OneFootRecovery* before = c.oneFootRecovery();
  p["swing_leg_R"][0] = 50.0;
  c.prepareParams(p)(c);
  EXPECT_NE(c.oneFootRecovery(), before);
  EXPECT_EQ(c.supportState().phase, SupportPhase::OneFoot);
  sensors.t = 0.001;
  c.step(sensors, cmd);
  EXPECT_EQ(c.supportState().phase, SupportPhase::OneFoot);
  EXPECT_TRUE(cmd.tau.allFinite());
  p["one_foot_recovery"][0] = 0.0;
  c.prepareParams(p)(c);
  EXPECT_EQ(c.oneFootRecovery(), nullptr);
  EXPECT_EQ(c.supportState().phase, SupportPhase::Double);
  sensors.t = 0.002;
  c.step(sensors, cmd);
  EXPECT_TRUE(cmd.tau.allFinite());
  EXPECT_EQ(c.telemetry().state, "balancing");
}

TEST(LqrController, PdDiagUsesTheClippedDiagonalOfTheLqrMomentumGains) {
  const engine::Scenario& s = shippedScenario("stand");
  const Model& model = *s.model;
  ParamValues p = defaults(LqrCost::Momentum, model);
  p["cop_guard"].setZero();
  const auto g = computeLqrGains(contextOf(s), LqrCost::Momentum, p);
  PdDiagController pd(contextOf(s), p);
  const int nv = model.nv;
  for (int j = 0; j < model.nj; ++j) {
    EXPECT_EQ(pd.gains().kp[j], std::max(0.0, g->K(j, 6 + j)));
    EXPECT_EQ(pd.gains().kd[j], std::max(0.0, g->K(j, nv + 6 + j)));
  }
  EXPECT_EQ(pd.gains().tau0, g->tau0);
  // its torque: pd_diag_test.cpp (the gravity compensation of the measured state)
}

TEST(LqrController, DesignFailuresAreClearErrors) {
  const engine::Scenario& s = shippedScenario("stand");
  ControllerContext ctx = contextOf(s);
  ctx.left_support = ctx.right_support = false;
  EXPECT_THROW(LqrController(ctx, LqrCost::Momentum, s.controller.params), std::invalid_argument);
  ctx = contextOf(s);
  ctx.left_sole_frame = "no_such_sole";
  EXPECT_THROW(LqrController(ctx, LqrCost::Momentum, s.controller.params), std::invalid_argument);
  // a sampled loop that cannot work at 1 kHz is refused with the reason
  ParamValues p = s.controller.params;
  p["R"].setConstant(1.0);
  p["R_acc"].setZero();
  p["Q_R_v"].setConstant(0.01);
  try {
    LqrController c(contextOf(s), LqrCost::Momentum, p);
    ADD_FAILURE() << "an unsampleable design was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sampled_unstable"), std::string::npos) << e.what();
  }
}

// the sampled check runs through the scenario's torque loop: the old loop of eq. 2.1, whose
// k_vc acts on the filtered finite-difference velocity, is refused under the robot's sensing
// (in simulation that robot fell 1.3 s into lqr_stand); the new loop of eq. 2.2 passes
TEST(LqrController, TheSampledCheckRunsThroughTheTorqueLoop) {
  const engine::Scenario& s = shippedScenario("stand");
  ControllerContext ctx = contextOf(s);
  ctx.joint_sensing = JointSensingDef{};  // the robot's
  ParamValues p = s.controller.params;
  p["R_acc"].setConstant(2e-4);
  ctx.torque_loop = eq22TorqueLoopDef(s.model->effortLimits());
  const auto ok = computeLqrGains(ctx, LqrCost::Momentum, p);
  EXPECT_EQ(ok->status, LqrStatus::Ok) << ok->message;
  EXPECT_LT(ok->sampled_spectral_radius, 1.0);
  ctx.torque_loop = eq21TorqueLoopDef(s.model->effortLimits());
  const auto old_loop = computeLqrGains(ctx, LqrCost::Momentum, p);
  EXPECT_EQ(old_loop->status, LqrStatus::SampledUnstable);
  EXPECT_NE(old_loop->message.find("torque loop"), std::string::npos) << old_loop->message;
  ctx.torque_loop.reset();  // an ideal torque source: only the sensing is in the loop
  EXPECT_EQ(computeLqrGains(ctx, LqrCost::Momentum, p)->status, LqrStatus::Ok);
}

TEST(LqrController, ChangingTheTypeCarriesOverTheSharedParameters) {
  const Model& model = *shippedScenario("stand").model;
  ParamValues momentum = defaults(LqrCost::Momentum, model);
  momentum.at("R").setConstant(130.0);
  momentum.at("left_load_share")[0] = 0.4;
  const ParamValues plain = carryOverParams(lqrParamSpecs(LqrCost::Plain), momentum, model.nj);
  EXPECT_EQ(plain.at("R"), Eigen::VectorXd::Constant(model.nj, 130.0));
  EXPECT_DOUBLE_EQ(plain.at("left_load_share")[0], 0.4);
  EXPECT_EQ(plain.count("Q_com"), 0u);  // momentum-only keys stay behind
  EXPECT_EQ(plain.at("Q_base_position"), defaults(LqrCost::Plain, model).at("Q_base_position"));
  // a value of the wrong size is not carried over, and out-of-bounds values are refused
  ParamValues odd = momentum;
  odd.at("R").resize(3);
  EXPECT_EQ(carryOverParams(lqrParamSpecs(LqrCost::Plain), odd, model.nj).at("R"),
            defaults(LqrCost::Plain, model).at("R"));
  odd.at("left_load_share")[0] = 2.0;
  EXPECT_THROW(carryOverParams(lqrParamSpecs(LqrCost::Plain), odd, model.nj), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
