#pragma once
// The one-foot side of push recovery by contact switching (support_switch.hpp): for each
// stance foot the posture it balances about and the LQR designed there, and the references
// that lower the far foot and shift the weight back.
//
// One-foot posture (weight_shift_posture.hpp): the double-support posture with the CoM moved
// `one_foot_lean` of the lateral way to the stance sole and the far sole lifted by
// `swing_lift`. Its gains use the controller's cost and parameters with two additions for the
// swing leg:
//   - a cost on the swing sole's world pose and velocity (`swing_sole_weight`,
//     `swing_sole_rate_weight`), so that the foot stays over its place whatever the pelvis
//     does, and lands there;
//   - R of the swing-leg joints times `swing_leg_R`: with R unchanged the law used the swing
//     leg as a reaction mass and pushed the lifted foot into the ground within 30 ms of the
//     switch (docs/lqr.md).
// The stance foot is guarded by the CoP clamp with its own margin, `one_foot_cop_margin`.
// References, q [+] s(tau) dq with the smoothstep s = 3 tau^2 - 2 tau^3, v = (ds/dt) dq:
//   Lowering     from the one-foot posture to the same posture with the far sole on the
//                ground, over `lower_time` (one-foot gains)
//   Recentering  from there to the double-support posture, over `recenter_time`
//                (double-support gains)
// On every change between the double-support and a one-foot law the torque is blended
// linearly from the old law to the new over `switch_blend_time` (thesis sec. 4.4 blends the
// gains to avoid torque jumps).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "control/controller/contact_wrench_guard.hpp"
#include "control/controller/controller.hpp"
#include "control/controller/cop_guard.hpp"
#include "control/controller/param_spec.hpp"
#include "control/controller/support_switch.hpp"
#include "control/lqr/lqr_design.hpp"
#include "control/model/data.hpp"

namespace pushsim::control {

struct OneFootLaw {
  ControllerContext ctx;  // one support; q_ref is the one-foot posture (far sole lifted)
  std::shared_ptr<const LqrGains> gains;
  CopGuard cop_guard;
  ContactWrenchGuard wrench_guard;  // disabled on one foot (lqr_params.hpp)
  Eigen::VectorXd q_down;           // the one-foot posture with the far sole on the ground
  Eigen::VectorXd dq_lower;         // q_down [-] ctx.q_ref
  Eigen::VectorXd dq_recenter;      // double-support posture [-] q_down
};

struct OneFootRecovery {
  SupportSwitchDef switching;
  OneFootLaw laws[2];                                   // left stance, right stance
  Eigen::Vector3d p_WMid = Eigen::Vector3d::Zero();      // soles' midpoint, double support [m]
  Eigen::Vector3d e_WLateral = Eigen::Vector3d::UnitY(); // unit, horizontal, right -> left sole
  double omega = 0.0;                                    // sqrt(g / z_c) [1/s]
  double blend_time = 0.05;                              // [s]
};

/// The parameters of one-foot recovery (part of lqrParamSpecs()).
std::vector<ParamSpec> oneFootRecoveryParamSpecs();

/// The design for the context's double-support posture, or nullptr when `one_foot_recovery`
/// is 0 or the context is not in double support. Takes two LQR designs (~20-40 ms).
/// @throws std::invalid_argument if a one-foot posture cannot be reached or a one-foot design
///   fails (the message names the stance foot and the status), or as lqrProblemFromParams().
std::shared_ptr<const OneFootRecovery> makeOneFootRecovery(const ControllerContext& ctx,
                                                           LqrCost cost,
                                                           const ParamValues& params);

/// The lateral DCM [m] of the state (q, v) (support_switch.hpp). No allocation.
double lateralDcm(const Model& model, Data& data, const OneFootRecovery& recovery,
                  const Eigen::VectorXd& q, const Eigen::VectorXd& v);

/// q_ref, v_ref of a phase other than Double at time t [s]. No allocation.
void phaseReference(const Model& model, const OneFootRecovery& recovery,
                    const SupportSwitchState& state, const Eigen::VectorXd& q_double, double t,
                    Eigen::VectorXd& q_ref, Eigen::VectorXd& v_ref);

}  // namespace pushsim::control
