#pragma once
// Parameters of the walking controller `walking_lqr` as ParamSpecs, mapped once to the Def
// structs of its layers (DESIGN.md: string-keyed values stay at the edge). The stabilizer's
// keys are those of `lqr_momentum` (lqr_params.hpp), so tuning carries over between the two;
// the one-foot recovery's phase keys do not apply (walking has its own contact machinery).
#include <vector>

#include "control/controller/param_spec.hpp"
#include "control/walking/feedforward_torque.hpp"
#include "control/walking/footstep_checks.hpp"
#include "control/walking/step_timing.hpp"
#include "control/hand/hand_phase.hpp"
#include "control/wbc/id_qp.hpp"

namespace pushsim::control {

/// How the torque moves from one gain set to the next on a change of contact state.
enum class GainBlend {
  Direct = 0,  // linearly from the old law to the new over the blend time
  ViaPd = 1,   // old LQR -> independent-joint PD -> new LQR (thesis sec. 4.4), each half the time
};

/// What plans the CoM and the footsteps.
enum class WalkingPlanner {
  Preview = 0,  // ZMP preview control on the footsteps as given (thesis ch. 4)
  Mpc = 1,      // the footstep MPC from the measured state (thesis sec. 5.3.1)
};

/// What tracks the reference.
enum class WalkingStabilizer {
  Lqr = 0,   // the LQR gain library (thesis ch. 4)
  IdQp = 1,  // the whole-body inverse-dynamics QP (thesis sec. 5.4.2)
};

/// Everything `walking_lqr` reads from its parameters, besides the LQR design itself.
struct WalkingControlDef {
  // ZMP preview control (Kajita 2003; CONTROL_NOTES 5.1)
  double preview_period = 0.005;   // T [s]
  double preview_horizon = 1.6;    // N_L T [s]
  double preview_Qe = 1.0;         // weight of the ZMP error
  double preview_R = 1e-6;         // weight of the jerk
  Eigen::Vector2d zmp_offset_S = Eigen::Vector2d::Zero();  // ZMP point from the sole's centre [m]
  // swing
  double swing_height = 0.05;       // [m]
  double touchdown_velocity = 0.1;  // downward sole speed at the planned touchdown [m/s]
  // contact estimation
  double touchdown_force = 60.0;    // [N]
  double liftoff_force = 20.0;      // [N]
  double touchdown_timeout = 0.3;   // after the planned touchdown, a missing touchdown [s]
  double min_swing_fraction = 0.5;  // earliest share of the swing a touchdown is accepted at
  // gain library
  int poses_per_contact = 3;        // 1, 3 or 5 linearizations per contact state
  double single_support_lean = 0.7; // one-foot poses: CoM this share of the way to the stance sole
  double double_support_lean = 0.6; // double-support poses: the outermost CoM shift, as a share
  bool plan_stances = false;        // double-support poses also at the plan's other stances
  GainBlend blend = GainBlend::Direct;
  double blend_time = 0.005;        // [s]
  // feed-forward contact force distribution in double support
  ContactForceDistributionDef distribution;
  // the stabilizer and the ID-QP's def (the idqp_* keys)
  WalkingStabilizer stabilizer = WalkingStabilizer::Lqr;
  IdQpDef idqp;
  // the planner (the mpc_* keys: walking_params.cpp, docs/mpc.md)
  WalkingPlanner planner = WalkingPlanner::Preview;
  double mpc_period = 0.1;           // [s]
  int mpc_samples = 16;
  int mpc_max_steps = 4;
  double mpc_velocity_weight = 1.0;
  double mpc_zmp_weight = 1.0;
  double mpc_jerk_weight = 1e-5;
  double mpc_slack_weight = 1e6;
  double mpc_step_weight = 1000.0;
  StepReachDef mpc_reach{0.14, 0.10, 0.16, 0.32, 0.6};  // the robot's own; the gait's applies too
  double mpc_support_scale = 0.1;
  double mpc_double_support_scale = 0.5;
  double mpc_freeze_before = 0.2;    // [s]
  double mpc_state_feedback = 0.3;
  double mpc_feedback_horizon = 0.6;  // [s]
  // adapting the next step's timing to a push (step_timing.hpp), off: the gait's timing
  bool mpc_step_timing = false;
  StepTimingDef mpc_timing;
  double arm_posture_weight = 1e-4;  // the ID-QP posture weight of the arms' joints [-]
  // the hand on the wall (planner mpc, stabilizer id_qp)
  bool hand_contact = false;
  HandPhaseDef hand;
  double hand_press = 0.02;  // [m]
  double hand_approach_gap = 0.04;   // [m]
  double hand_approach_speed = 0.3;  // [m/s]
  double hand_palm_tilt = 0.0;       // the palm's normal aimed this close to -n [rad]
  bool hand_palm_normal_only = true;  // the attitude task leaves the twist about the normal free
  bool hand_force = true;
  bool hand_slack_delay = false;  // N_D of Alg. 1 step 2 in the MPC
  bool hand_return_path = true;  // the arm back along a path (false: the posture alone)
  bool hand_measured_slack = false;  // the hand reads a solve from the measured state
  bool hand_slack_along_normal = false;  // the hand decides on the slack along the wall's normal
  bool hand_release_out_of_reach = true;  // in contact, a held point out of the arm's reach lets go
  double hand_force_gain = 0.0;   // [-]
  double hand_max_force = 150.0;  // [N]
  double hand_torso_weight = 0.0;  // the ID-QP's chest task while reaching or pushing, 0: none [-]
  // the trunk tipping towards the wall needs the hand, as a slack above the threshold does
  // (docs/hand.md sec. 14): its rate of tipping [1/s] and its lean [rad] past which; 0: off
  double hand_tip_rate = 0.0;
  double hand_tip_angle = 0.0;
  // the tip counts only with a candidate within this palm travel [m], 0: any
  double hand_tip_reach = 0.0;
  // idle, the palm held hand_ready_gap off the nearest candidate it reaches [m] (0: off), its
  // reference taken there by a critically damped filter of natural frequency hand_ready_rate
  // [1/s] (docs/hand.md sec. 16)
  double hand_ready_gap = 0.0;
  double hand_ready_rate = 6.0;
  double hand_ready_torso_weight = 0.0;  // the ID-QP's chest task while held out, 0: none [-]
  double hand_ready_reach = 0.5;  // held out only to a candidate within this palm travel [m]
  // recovery steps from standing (planner mpc)
  int recovery_steps = 0;
  double recovery_dcm_scale = 0.8;   // [-]
  double recovery_shift = 0.15;      // [s]
  double recovery_state_feedback = 1.0;  // [-]
  double recovery_single_support = 0.6;  // [s]
  double recovery_double_support = 0.1;  // [s]
};

/// The parameters of `walking_lqr`.
std::vector<ParamSpec> walkingParamSpecs();

/// The walking Def of complete, validated values.
/// @throws std::invalid_argument as validateParams, or on an even poses_per_contact.
WalkingControlDef walkingControlDef(const ParamValues& params, int nj);

/// The `lqr_momentum` values of the stabilizer: the keys both types share from `params`, the
/// rest at their defaults (left_load_share is set per pose by the gain library).
ParamValues stabilizerParams(const ParamValues& params, int nj);

}  // namespace pushsim::control
