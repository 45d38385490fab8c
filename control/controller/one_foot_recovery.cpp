#include "control/controller/one_foot_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/controller/gain_library.hpp"
#include "control/controller/lqr_params.hpp"
#include "control/model/configuration.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/weight_shift_posture.hpp"

namespace pushsim::control {
namespace {

using PShape = ParamSpec::Shape;

double param(const ParamValues& p, const char* key) { return p.at(key)[0]; }

// smoothstep of tau clamped to [0, 1], and its derivative
double smoothstep(double tau, double& dsdtau) {
  if (tau <= 0.0 || tau >= 1.0) {
    dsdtau = 0.0;
    return tau <= 0.0 ? 0.0 : 1.0;
  }
  dsdtau = 6.0 * tau * (1.0 - tau);
  return tau * tau * (3.0 - 2.0 * tau);
}

OneFootLaw makeLaw(const ControllerContext& ctx, LqrCost cost, const ParamValues& params,
                   Stance stance, const Eigen::Vector3d& p_WCom_target) {
  const Model& model = *ctx.model;
  const bool left = stance == Stance::Left;
  const char* side = left ? "left" : "right";
  const std::vector<std::string> soles = {ctx.left_sole_frame, ctx.right_sole_frame};
  const Eigen::Vector3d lift(0.0, 0.0, param(params, "swing_lift"));
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();

  OneFootLaw law;
  const WeightShiftResult down = weightShiftPosture(model, ctx.q_ref, soles, {none, none}, p_WCom_target);
  const WeightShiftResult up =
      weightShiftPosture(model, ctx.q_ref, soles, {left ? none : lift, left ? lift : none}, p_WCom_target);
  if (!down.converged || !up.converged) {
    throw std::invalid_argument(std::string("one-foot recovery: no posture with the CoM over the ") +
                                side + " foot (residual " +
                                std::to_string(std::max(down.residual, up.residual)) +
                                "): lower one_foot_lean or swing_lift");
  }
  law.ctx = ctx;
  law.ctx.left_support = left;
  law.ctx.right_support = !left;
  law.ctx.q_ref = up.q;
  law.ctx.motions.clear();
  law.q_down = down.q;
  law.dq_lower = difference(model, up.q, down.q);
  law.dq_recenter = difference(model, down.q, ctx.q_ref);

  // the one-foot design of the gain library (swing-sole cost, swing leg's R, the stance
  // foot's CoP clamp with its own margin), at the lifted posture
  GainPoseDef pose;
  pose.support = left ? SupportState::Left : SupportState::Right;
  pose.q = up.q;
  pose.left_share = param(params, "left_load_share");
  pose.label = std::string("one foot, ") + side;
  GainSet set;
  try {
    set = designGainSet(ctx, cost, params, pose);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("one-foot recovery: the design on the ") + side + " foot failed: " +
                                e.what());
  }
  law.gains = std::move(set.gains);
  law.cop_guard = std::move(set.cop_guard);
  law.wrench_guard = std::move(set.wrench_guard);
  return law;
}

}  // namespace

std::vector<ParamSpec> oneFootRecoveryParamSpecs() {
  return {
      {"one_foot_recovery", PShape::Scalar, 1, 0.0, 0.0, 1.0, "-",
       "1: in double support, lift the far foot when a sideways push takes the lateral DCM past "
       "lift_dcm, balance on the other foot with gains designed there, then put the foot down and "
       "shift back (thesis sec. 4.4; support_switch.hpp)"},
      {"lift_dcm", PShape::Scalar, 1, 0.09, 0.01, 1.0, "m",
       "one-foot recovery: the lateral DCM, from the soles' midpoint, that lifts the far foot"},
      {"one_foot_lean", PShape::Scalar, 1, 0.7, 0.0, 1.0, "-",
       "one-foot recovery: the one-foot posture's CoM, as the share of the lateral way to the stance sole"},
      {"swing_lift", PShape::Scalar, 1, 0.02, 0.0, 0.2, "m",
       "one-foot recovery: how high the one-foot posture holds the far sole"},
      {"swing_sole_weight", PShape::Scalar, 1, 1e4, 0.0, 1e8, "1/m^2, 1/rad^2",
       "one-foot recovery: weight of the far sole's world pose in the one-foot cost"},
      {"swing_sole_rate_weight", PShape::Scalar, 1, 1.0, 0.0, 1e6, "1/(m/s)^2, 1/(rad/s)^2",
       "one-foot recovery: weight of the far sole's world velocity in the one-foot cost"},
      {"swing_leg_R", PShape::Scalar, 1, 30.0, 1e-3, 1e6, "-",
       "one-foot recovery: factor on R of the swing leg's joints in the one-foot design"},
      {"hold_tolerance", PShape::Scalar, 1, 0.02, 0.001, 1.0, "m",
       "one-foot recovery: the DCM this close to the one-foot posture's CoM ends the hold"},
      {"min_hold_time", PShape::Scalar, 1, 0.2, 0.0, 10.0, "s",
       "one-foot recovery: the shortest time on one foot"},
      {"lower_time", PShape::Scalar, 1, 0.3, 0.01, 10.0, "s",
       "one-foot recovery: time to lower the far sole to the ground"},
      {"touchdown_force", PShape::Scalar, 1, 50.0, 1.0, 1e4, "N",
       "one-foot recovery: the far foot's measured force that counts as touchdown"},
      {"recenter_time", PShape::Scalar, 1, 1.0, 0.01, 10.0, "s",
       "one-foot recovery: time to shift back to the double-support posture"},
      {"one_foot_cop_margin", PShape::Scalar, 1, 0.004, 0.0, 0.05, "m",
       "one-foot recovery: the stance sole shrunk by this for the CoP clamp on one foot (through "
       "the eq. 2.2 torque loop 0.01 did better, docs/lqr.md)"},
      {"switch_blend_time", PShape::Scalar, 1, 0.05, 0.001, 1.0, "s",
       "one-foot recovery: the torque blends from the old law to the new over this time"},
  };
}

std::shared_ptr<const OneFootRecovery> makeOneFootRecovery(const ControllerContext& ctx,
                                                           LqrCost cost,
                                                           const ParamValues& params) {
  if (param(params, "one_foot_recovery") < 0.5 || !ctx.left_support || !ctx.right_support) {
    return nullptr;
  }
  const Model& model = *ctx.model;
  Data data(model);
  forwardKinematics(model, data, ctx.q_ref);
  const Eigen::Vector3d p_WL = framePlacement(model, data, model.frameIndex(ctx.left_sole_frame)).translation();
  const Eigen::Vector3d p_WR = framePlacement(model, data, model.frameIndex(ctx.right_sole_frame)).translation();
  const Eigen::Vector3d p_WCom = centerOfMass(model, data, ctx.q_ref);

  auto r = std::make_shared<OneFootRecovery>();
  r->p_WMid = 0.5 * (p_WL + p_WR);
  r->e_WLateral = p_WL - p_WR;
  r->e_WLateral.z() = 0.0;
  if (r->e_WLateral.norm() < 1e-6) {
    throw std::invalid_argument("one-foot recovery: the soles of the posture are not side by side");
  }
  r->e_WLateral.normalize();
  const double z_c = p_WCom.z() - r->p_WMid.z();
  if (!(z_c > 0.0)) throw std::invalid_argument("one-foot recovery: the CoM is not above the soles");
  r->omega = std::sqrt(model.gravity_W.norm() / z_c);
  r->blend_time = param(params, "switch_blend_time");

  SupportSwitchDef& sw = r->switching;
  sw.lift_dcm = param(params, "lift_dcm");
  sw.hold_tolerance = param(params, "hold_tolerance");
  sw.min_hold_time = param(params, "min_hold_time");
  sw.lower_time = param(params, "lower_time");
  sw.touchdown_force = param(params, "touchdown_force");
  sw.recenter_time = param(params, "recenter_time");
  const double lean = param(params, "one_foot_lean");
  for (const Stance stance : {Stance::Left, Stance::Right}) {
    const int s = static_cast<int>(stance);
    const Eigen::Vector3d& p_WSole = stance == Stance::Left ? p_WL : p_WR;
    // move the CoM laterally only: a share of the way to the stance sole along e_WLateral
    const double shift = lean * (p_WSole - p_WCom).dot(r->e_WLateral);
    const Eigen::Vector3d target = p_WCom + shift * r->e_WLateral;
    sw.lean[s] = (target - r->p_WMid).dot(r->e_WLateral);
    r->laws[s] = makeLaw(ctx, cost, params, stance, target);
  }
  return r;
}

double lateralDcm(const Model& model, Data& data, const OneFootRecovery& recovery,
                  const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  jacobianCenterOfMass(model, data, q);
  const Eigen::Vector3d v_WCom = data.J_Com * v;
  return (data.p_WCom + v_WCom / recovery.omega - recovery.p_WMid).dot(recovery.e_WLateral);
}

void phaseReference(const Model& model, const OneFootRecovery& recovery,
                    const SupportSwitchState& state, const Eigen::VectorXd& q_double, double t,
                    Eigen::VectorXd& q_ref, Eigen::VectorXd& v_ref) {
  const OneFootLaw& law = recovery.laws[static_cast<int>(state.stance)];
  const double elapsed = t - state.t_phase;
  double ds = 0.0;
  switch (state.phase) {
    case SupportPhase::Double:
      q_ref = q_double;
      v_ref.setZero();
      return;
    case SupportPhase::OneFoot:
      q_ref = law.ctx.q_ref;
      v_ref.setZero();
      return;
    case SupportPhase::Lowering: {
      const double T = recovery.switching.lower_time;
      const double s = smoothstep(elapsed / T, ds);
      integrate(model, law.ctx.q_ref, law.dq_lower, s, q_ref);
      v_ref = law.dq_lower * (ds / T);
      return;
    }
    case SupportPhase::Recentering: {
      const double T = recovery.switching.recenter_time;
      const double s = smoothstep(elapsed / T, ds);
      integrate(model, law.q_down, law.dq_recenter, s, q_ref);
      v_ref = law.dq_recenter * (ds / T);
      return;
    }
  }
}

}  // namespace pushsim::control
