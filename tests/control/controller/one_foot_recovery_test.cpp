// The one-foot recovery design (one_foot_recovery.hpp) on the shipped double-support push
// scenario: postures, gains, DCM and references.
#include "control/controller/one_foot_recovery.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/model/configuration.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "tests/control/controller/lqr_test_support.hpp"

namespace pushsim::control {
namespace {

struct Fixture {
  engine::Scenario s = engine::loadScenario(
      pushsim::testing::sourcePath("scenarios/lqr_push_double_support.yaml"));
  ControllerContext ctx = testing::contextOf(s);
  ParamValues params = s.controller.params;
  Fixture() { params.at("one_foot_recovery")[0] = 1.0; }
};

Eigen::Vector3d soleAt(const Model& model, const Eigen::VectorXd& q, const std::string& sole) {
  Data data(model);
  forwardKinematics(model, data, q);
  return framePlacement(model, data, model.frameIndex(sole)).translation();
}

TEST(OneFootRecovery, IsOffUnlessAskedAndInDoubleSupport) {
  Fixture f;
  ParamValues off = f.params;
  off.at("one_foot_recovery")[0] = 0.0;
  EXPECT_EQ(makeOneFootRecovery(f.ctx, LqrCost::Momentum, off), nullptr);
  ControllerContext one = f.ctx;
  one.right_support = false;
  EXPECT_EQ(makeOneFootRecovery(one, LqrCost::Momentum, f.params), nullptr);
}

// each stance gets a posture with the CoM `one_foot_lean` of the way to its sole and the
// other sole `swing_lift` up, and gains designed on that foot alone
TEST(OneFootRecovery, DesignsAPostureAndGainsPerStanceFoot) {
  Fixture f;
  const Model& model = *f.ctx.model;
  const auto rec = makeOneFootRecovery(f.ctx, LqrCost::Momentum, f.params);
  ASSERT_NE(rec, nullptr);
  ParamValues plain_R = f.params;
  plain_R.at("swing_leg_R")[0] = 1.0;
  const auto rec1 = makeOneFootRecovery(f.ctx, LqrCost::Momentum, plain_R);
  Data data(model);
  const Eigen::Vector3d c0 = centerOfMass(model, data, f.ctx.q_ref);
  EXPECT_NEAR(rec->omega, std::sqrt(9.81 / c0.z()), 1e-9);
  EXPECT_LT((rec->e_WLateral - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  const double lean = f.params.at("one_foot_lean")[0];
  const double lift = f.params.at("swing_lift")[0];
  for (const Stance stance : {Stance::Left, Stance::Right}) {
    const OneFootLaw& law = rec->laws[static_cast<int>(stance)];
    const bool left = stance == Stance::Left;
    const std::string& stance_sole = left ? f.ctx.left_sole_frame : f.ctx.right_sole_frame;
    const std::string& swing_sole = left ? f.ctx.right_sole_frame : f.ctx.left_sole_frame;
    EXPECT_EQ(law.ctx.left_support, left);
    EXPECT_EQ(law.ctx.right_support, !left);
    ASSERT_EQ(law.gains->status, LqrStatus::Ok) << law.gains->message;
    EXPECT_EQ(law.gains->q0, law.ctx.q_ref);
    const double sole_y = soleAt(model, f.ctx.q_ref, stance_sole).y();
    const Eigen::Vector3d c = centerOfMass(model, data, law.ctx.q_ref);
    EXPECT_NEAR(c.y(), lean * sole_y, 1e-9);
    EXPECT_NEAR(c.x(), c0.x(), 1e-9);
    EXPECT_NEAR(rec->switching.lean[static_cast<int>(stance)], lean * sole_y, 1e-9);
    EXPECT_NEAR(soleAt(model, law.ctx.q_ref, swing_sole).z(), lift, 1e-9);
    EXPECT_NEAR(soleAt(model, law.q_down, swing_sole).z(), 0.0, 1e-9);
    EXPECT_LT((soleAt(model, law.ctx.q_ref, stance_sole) - soleAt(model, f.ctx.q_ref, stance_sole)).norm(), 1e-9);
    EXPECT_LT((centerOfMass(model, data, law.q_down) - c).norm(), 1e-9);
    // the stance foot's CoP clamp has the one-foot margin; the wrench guard is off on one foot
    EXPECT_EQ(law.cop_guard.margin, f.params.at("one_foot_cop_margin")[0]);
    ASSERT_EQ(law.cop_guard.feet.size(), 1u);
    EXPECT_EQ(law.cop_guard.feet[0].sole_frame, stance_sole);
    EXPECT_FALSE(law.wrench_guard.enabled);
    // the swing leg's torques cost swing_leg_R times more (R's R_acc part is the same)
    const Eigen::MatrixXd& R1 = rec1->laws[static_cast<int>(stance)].gains->R;
    const int hip = model.jointIndex(left ? "r_hip_aa" : "l_hip_aa");
    const int arm = model.jointIndex("l_shoulder_aa");
    const double effort_hip = model.effortLimits()[hip];
    EXPECT_NEAR((law.gains->R(hip, hip) - R1(hip, hip)) * effort_hip * effort_hip,
                f.params.at("R")[hip] * (f.params.at("swing_leg_R")[0] - 1.0), 1e-9);
    EXPECT_EQ(law.gains->R(arm, arm), R1(arm, arm));
  }
  // mirror images of each other
  EXPECT_NEAR(rec->switching.lean[0], -rec->switching.lean[1], 1e-9);
}

TEST(OneFootRecovery, LateralDcmIsTheCapturePointAlongTheFeetAxis) {
  Fixture f;
  const Model& model = *f.ctx.model;
  const auto rec = makeOneFootRecovery(f.ctx, LqrCost::Momentum, f.params);
  ASSERT_NE(rec, nullptr);
  Data data(model);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  EXPECT_NEAR(lateralDcm(model, data, *rec, f.ctx.q_ref, v), 0.0, 1e-9);
  // the whole robot moving sideways at 0.35 m/s (base velocity in base axes: upright base)
  v[1] = 0.35;
  EXPECT_NEAR(lateralDcm(model, data, *rec, f.ctx.q_ref, v), 0.35 / rec->omega, 1e-9);
  // forward motion does not count
  v.setZero();
  v[0] = 0.5;
  EXPECT_NEAR(lateralDcm(model, data, *rec, f.ctx.q_ref, v), 0.0, 1e-9);
  // the one-foot posture's CoM is at its lean
  v.setZero();
  EXPECT_NEAR(lateralDcm(model, data, *rec, rec->laws[0].ctx.q_ref, v), rec->switching.lean[0], 1e-9);
}

TEST(OneFootRecovery, ReferencesLowerTheFootThenShiftBackSmoothly) {
  Fixture f;
  const Model& model = *f.ctx.model;
  const auto rec = makeOneFootRecovery(f.ctx, LqrCost::Momentum, f.params);
  ASSERT_NE(rec, nullptr);
  const OneFootLaw& law = rec->laws[1];
  Eigen::VectorXd q(model.nq), v(model.nv);
  const double T_low = rec->switching.lower_time, T_back = rec->switching.recenter_time;
  SupportSwitchState st{SupportPhase::OneFoot, Stance::Right, 2.0};
  phaseReference(model, *rec, st, f.ctx.q_ref, 2.5, q, v);
  EXPECT_EQ(q, law.ctx.q_ref);
  EXPECT_EQ(v.norm(), 0.0);
  st = {SupportPhase::Lowering, Stance::Right, 2.0};
  phaseReference(model, *rec, st, f.ctx.q_ref, 2.0, q, v);
  EXPECT_LT(difference(model, q, law.ctx.q_ref).norm(), 1e-12);
  EXPECT_EQ(v.norm(), 0.0);
  // half-way: half the path, at 1.5 times the mean speed (smoothstep)
  phaseReference(model, *rec, st, f.ctx.q_ref, 2.0 + 0.5 * T_low, q, v);
  EXPECT_LT((difference(model, law.ctx.q_ref, q) - 0.5 * law.dq_lower).norm(), 1e-9);
  EXPECT_LT((v - 1.5 * law.dq_lower / T_low).norm(), 1e-9);
  phaseReference(model, *rec, st, f.ctx.q_ref, 2.0 + T_low + 0.1, q, v);
  EXPECT_LT(difference(model, q, law.q_down).norm(), 1e-12);
  EXPECT_EQ(v.norm(), 0.0);
  st = {SupportPhase::Recentering, Stance::Right, 3.0};
  phaseReference(model, *rec, st, f.ctx.q_ref, 3.0 + T_back, q, v);
  EXPECT_LT(difference(model, q, f.ctx.q_ref).norm(), 1e-9);
  // v_ref is the derivative of q_ref
  const double t = 3.0 + 0.3 * T_back, h = 1e-6;
  Eigen::VectorXd q1(model.nq), q2(model.nq), v1(model.nv);
  phaseReference(model, *rec, st, f.ctx.q_ref, t - h, q1, v1);
  phaseReference(model, *rec, st, f.ctx.q_ref, t + h, q2, v1);
  phaseReference(model, *rec, st, f.ctx.q_ref, t, q, v);
  EXPECT_LT((difference(model, q1, q2) / (2.0 * h) - v).norm(), 1e-6 * v.norm());
}

}  // namespace
}  // namespace pushsim::control
