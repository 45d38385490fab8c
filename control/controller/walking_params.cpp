#include "control/controller/walking_params.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "control/controller/lqr_params.hpp"

namespace pushsim::control {
namespace {

using PShape = ParamSpec::Shape;

// lqr_momentum keys that belong to the one-foot recovery's phase machine or are chosen per
// pose: walking does not read them
const std::set<std::string>& notShared() {
  static const std::set<std::string> keys = {
      "left_load_share", "one_foot_recovery", "lift_dcm",      "one_foot_lean", "swing_lift",
      "hold_tolerance",  "min_hold_time",     "lower_time",    "touchdown_force",
      "recenter_time",   "switch_blend_time"};
  return keys;
}

double get(const ParamValues& p, const char* key) { return p.at(key)[0]; }

}  // namespace

std::vector<ParamSpec> walkingParamSpecs() {
  std::vector<ParamSpec> specs;
  for (ParamSpec& s : lqrParamSpecs(LqrCost::Momentum)) {
    if (notShared().count(s.key) != 0) continue;
    // a foot about to lift must be able to give its load away
    if (s.key == "min_foot_force") {
      s.default_value = 0.0;
      s.help = "contact wrench guard in double support: the normal force each foot keeps at "
               "least, by the model (0 lets the next swing foot unload)";
    }
    specs.push_back(std::move(s));
  }
  const std::vector<ParamSpec> walking = {
      {"preview_period", PShape::Scalar, 1, 0.005, 0.001, 0.05, "s",
       "ZMP preview control: period of the cart-table model (a multiple of the control period)"},
      {"preview_horizon", PShape::Scalar, 1, 1.6, 0.1, 5.0, "s",
       "ZMP preview control: how far ahead the ZMP reference is previewed (N_L periods)"},
      {"preview_Qe", PShape::Scalar, 1, 1.0, 1e-9, 1e9, "1/m^2",
       "ZMP preview control: weight of the ZMP tracking error (Kajita 2003)"},
      {"preview_R", PShape::Scalar, 1, 1e-6, 1e-12, 1e3, "1/(m/s^3)^2",
       "ZMP preview control: weight of the CoM jerk"},
      {"zmp_offset_x", PShape::Scalar, 1, 0.0, -0.2, 0.2, "m",
       "the ZMP reference on a stance sole, forward of the sole's centre"},
      {"zmp_offset_y", PShape::Scalar, 1, 0.0, -0.2, 0.2, "m",
       "the ZMP reference on a stance sole, left of the sole's centre"},
      {"swing_height", PShape::Scalar, 1, 0.05, 0.005, 0.3, "m", "swing: apex of the sole above the ground"},
      {"touchdown_velocity", PShape::Scalar, 1, 0.1, 0.0, 1.0, "m/s",
       "swing: downward speed of the sole reference at the planned touchdown (thesis sec. 4.4: "
       "land with a non-zero velocity so that contact is made)"},
      {"touchdown_force", PShape::Scalar, 1, 60.0, 1.0, 1e4, "N",
       "contact estimator: the normal force above which a swing foot has landed"},
      {"liftoff_force", PShape::Scalar, 1, 20.0, 0.0, 1e4, "N",
       "contact estimator: the normal force below which a foot is off the ground"},
      {"touchdown_timeout", PShape::Scalar, 1, 0.3, 0.01, 10.0, "s",
       "contact estimator: a swing foot still in the air this long after its planned touchdown "
       "is a missing touchdown"},
      {"min_swing_fraction", PShape::Scalar, 1, 0.5, 0.0, 1.0, "-",
       "contact estimator: the earliest share of the swing at which a touchdown counts"},
      {"poses_per_contact", PShape::Scalar, 1, 3.0, 1.0, 5.0, "-",
       "gain library: linearization poses per contact state, 1, 3 or 5 (thesis sec. 4.3); with 1 "
       "the centred double-support design cannot hold the CoM over one foot for long (it fell in "
       "the 1.8 s double supports and the thesis Table 4.1 shifts, docs/walking.md)"},
      {"single_support_lean", PShape::Scalar, 1, 0.7, 0.0, 1.0, "-",
       "gain library: the one-foot poses' CoM, as the share of the lateral way to the stance sole"},
      {"double_support_lean", PShape::Scalar, 1, 0.6, 0.0, 1.0, "-",
       "gain library, 3 or 5 poses: the outermost double-support pose's CoM, as the share of the "
       "way to a sole"},
      {"plan_stances", PShape::Scalar, 1, 0.0, 0.0, 1.0, "-",
       "gain library: 1 designs the double-support sets also at every other stance of the plan "
       "(feet staggered by a step); 0 only at the posture's side-by-side stance (walking forward "
       "the two gave the same ZMP and CoM tracking, docs/walking.md)"},
      {"blend_time", PShape::Scalar, 1, 0.005, 0.001, 1.0, "s",
       "on a change of gain set the torque blends from the old law to the new over this time; "
       "keep it short: a law designed for a welded foot drives a free one unstably and the other "
       "way round (20 ms direct: 272 N m torque jumps; 50 ms: the swing leg diverges, "
       "docs/walking.md)"},
      {"ff_cop_length", PShape::Scalar, 1, 0.05, 1e-3, 1.0, "m",
       "feed-forward force split in double support: CoP offset that costs like a tangential "
       "force equal to the load"},
      {"ff_margin", PShape::Scalar, 1, 0.01, 0.0, 0.05, "m",
       "feed-forward force split: each sole shrunk by this for its CoP"},
      {"ff_friction", PShape::Scalar, 1, 0.7, 0.01, 10.0, "-",
       "feed-forward force split: friction coefficient of the pyramid"},
  };
  for (const ParamSpec& s : walking) specs.push_back(s);
  ParamSpec blend{"gain_blend", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
                  "direct: the torque blends from the old law to the new; via_pd: old LQR -> "
                  "independent-joint PD -> new LQR, half the blend time each (thesis sec. 4.4)"};
  blend.choices = {"direct", "via_pd"};
  specs.push_back(blend);
  ParamSpec planner{"planner", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
                    "preview: the ZMP preview walks the footsteps as planned (thesis ch. 4); mpc: "
                    "the footstep MPC replans the CoM and moves the steps from the measured state "
                    "every mpc_period (thesis sec. 5.3.1, docs/mpc.md)"};
  planner.choices = {"preview", "mpc"};
  planner.live = false;
  specs.push_back(planner);
  ParamSpec stabilizer{"stabilizer", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
                       "lqr: the LQR gain library tracks the reference (thesis ch. 4); id_qp: the "
                       "whole-body inverse-dynamics QP at every tick (thesis sec. 5.4.2, "
                       "docs/id_qp.md), with the LQR library as its fallback when a solve fails"};
  stabilizer.choices = {"lqr", "id_qp"};
  stabilizer.live = false;
  specs.push_back(stabilizer);
  ParamSpec hand{"hand_contact", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
                 "off: no hand; on: with the MPC and the ID-QP, a slack above hand_slack_threshold "
                 "sends the hand on the wall's side to the nearest contact point it reaches "
                 "(thesis Alg. 1; docs/hand.md, sec. 9)"};
  hand.choices = {"off", "on"};
  hand.live = false;
  specs.push_back(hand);
  const std::vector<ParamSpec> idqp = {
      {"idqp_com_weight", PShape::Scalar, 1, 10.0, 0.0, 1e6, "-", "ID-QP: weight of the CoM task"},
      {"idqp_com_kp", PShape::Scalar, 1, 50.0, 0.0, 1e5, "1/s^2", "ID-QP: CoM task stiffness (kd = 2 sqrt(kp))"},
      {"idqp_swing_weight", PShape::Scalar, 1, 10.0, 0.0, 1e6, "-", "ID-QP: weight of the swing sole task"},
      {"idqp_swing_kp", PShape::Scalar, 1, 400.0, 0.0, 1e5, "1/s^2", "ID-QP: swing sole stiffness (kd = 2 sqrt(kp))"},
      {"idqp_base_weight", PShape::Scalar, 1, 1.0, 0.0, 1e6, "-", "ID-QP: weight of the pelvis orientation task"},
      {"idqp_base_kp", PShape::Scalar, 1, 100.0, 0.0, 1e5, "1/s^2", "ID-QP: pelvis orientation stiffness"},
      {"idqp_torso_weight", PShape::Scalar, 1, 0.0, 0.0, 1e6, "-",
       "ID-QP: weight of the chest orientation task, upright over the pelvis' heading (0: off; "
       "beside a wall it keeps the trunk from bending into it, docs/hand.md sec. 10)"},
      {"idqp_arm_posture_weight", PShape::Scalar, 1, 1e-4, 0.0, 1e6, "-",
       "ID-QP: the posture weight of the arms' joints (the hands' chains to the trunk); above "
       "idqp_posture_weight it keeps the arms from swinging in the redundancy (docs/hand.md sec. 10)"},
      {"hand_torso_weight", PShape::Scalar, 1, 0.0, 0.0, 1e6, "-",
       "hand: while the hand reaches or pushes, the weight of the chest orientation task (0: "
       "idqp_torso_weight's; the chest folding towards the wall takes the arm with it)"},
      {"idqp_torso_kp", PShape::Scalar, 1, 100.0, 0.0, 1e5, "1/s^2", "ID-QP: chest orientation stiffness"},
      {"idqp_posture_weight", PShape::Scalar, 1, 1e-4, 0.0, 1e6, "-",
       "ID-QP: weight of the posture task (the whole-body IK's joint reference)"},
      {"idqp_posture_kp", PShape::Scalar, 1, 25.0, 0.0, 1e5, "1/s^2", "ID-QP: posture stiffness"},
      {"idqp_cop_margin", PShape::Scalar, 1, 0.01, 0.0, 0.05, "m",
       "ID-QP: each standing sole's CoP is kept this far inside its edges"},
      {"idqp_stance_damping", PShape::Scalar, 1, 100.0, 0.0, 1e3, "1/s",
       "ID-QP: a standing sole that moves is decelerated at this rate (0: held rigid, eq. 3.4)"},
      {"idqp_limit_braking", PShape::Scalar, 1, 0.0, 0.0, 1e5, "rad/s^2",
       "ID-QP: every joint stays able to stop before its URDF limits braking at this rate "
       "(0: the stops left to the simulator; docs/id_qp.md, joint stops)"},
      {"idqp_hand_weight", PShape::Scalar, 1, 0.1, 0.0, 1e6, "-",
       "ID-QP: weight of the hand position task (1 rolled the pelvis while reaching, docs/hand.md)"},
      {"idqp_hand_kp", PShape::Scalar, 1, 100.0, 0.0, 1e5, "1/s^2", "ID-QP: hand position stiffness"},
      {"hand_palm_weight", PShape::Scalar, 1, 0.0, 0.0, 1e6, "-",
       "hand: weight of the palm's attitude task while the hand reaches and pushes, turning the "
       "palm to face the wall over the reach (0: off, the attitude free; docs/hand.md sec. 12)"},
      {"hand_palm_kp", PShape::Scalar, 1, 100.0, 0.0, 1e5, "1/s^2",
       "hand: stiffness of the palm's attitude task (kd = 2 sqrt(kp))"},
      {"hand_palm_task", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
       "hand: normal: the attitude task turns only the palm's normal (its twist about the normal "
       "free, so that the fingers may point where the arm's reach takes them); attitude: the "
       "whole attitude, the twist kept from the reach's start"},
      {"hand_palm_tilt", PShape::Scalar, 1, 0.0, 0.0, 1.5, "rad",
       "hand: the palm's normal is turned to within this angle of the wall's (0: flat on it); "
       "a palm already within it keeps its attitude"},
      {"hand_slack_threshold", PShape::Scalar, 1, 0.01, 1e-6, 1.0, "m",
       "hand: the MPC's largest ZMP slack that sends the hand to the wall"},
      {"hand_slack_axis", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
       "hand: the slack that sends the hand, keeps it on the wall and lets it go: any, the "
       "largest |S_i| (thesis Alg. 1); wall, the largest component of S_i along the wall's normal, "
       "the part a push on the wall can give (docs/hand.md sec. 13)"},
      {"hand_reach_speed", PShape::Scalar, 1, 1.0, 0.05, 10.0, "m/s", "hand: the palm's mean speed to the wall"},
      {"hand_reach_time_min", PShape::Scalar, 1, 0.2, 0.01, 2.0, "s",
       "hand: no reach's path to its point off the wall is quicker than this (a palm held out "
       "close to the wall, hand_ready_gap, has centimetres to go)"},
      {"hand_tip_rate", PShape::Scalar, 1, 0.0, 0.0, 100.0, "1/s",
       "hand: the trunk turning its top towards the wall faster than this (d/dt of the sine of "
       "its lean, near upright the lean's rate in rad/s) needs the hand, as a "
       "slack above the threshold does (the fall the LIPM's slack sees late: the upper body "
       "tipping over the stance foot; docs/hand.md sec. 14); 0: off"},
      {"hand_tip_angle", PShape::Scalar, 1, 0.0, 0.0, 1.5, "rad",
       "hand: the trunk leaning towards the wall farther than this from upright needs the hand "
       "(and keeps it on the wall); 0: off"},
      {"hand_tip_reach", PShape::Scalar, 1, 0.0, 0.0, 2.0, "m",
       "hand: the trunk's tip sends the hand only when the nearest candidate is within this "
       "palm travel (a long reach itself tips the walk: docs/hand.md secs. 14, 16); 0: any"},
      {"hand_ready_gap", PShape::Scalar, 1, 0.0, 0.0, 0.5, "m",
       "hand: while the hand is idle, the palm is held this far off the nearest candidate it "
       "reaches, so that a reach is short when it comes (the forearm no longer hangs where the "
       "chest folding towards the wall puts it on the wall; docs/hand.md sec. 16); 0: off, the "
       "arm left to the posture"},
      {"hand_ready_reach", PShape::Scalar, 1, 0.5, 0.01, 2.0, "m",
       "hand: the palm is held out only to a candidate within this palm travel of where it is (an "
       "arm held out at its full stretch tips the trunk towards the wall: docs/hand.md sec. 16); "
       "once out, it stays while the reach check finds a candidate, and comes back when none"},
      {"hand_ready_torso_weight", PShape::Scalar, 1, 0.0, 0.0, 1e6, "-",
       "hand: while the palm is held out (hand_ready_gap), the weight of the chest orientation "
       "task (0: idqp_torso_weight's; the arm's weight held out sags the chest towards the wall)"},
      {"hand_ready_rate", PShape::Scalar, 1, 6.0, 0.5, 50.0, "1/s",
       "hand: the natural frequency of the critically damped filter that takes the held-out "
       "palm's reference to its point off the wall (hand_ready_gap)"},
      {"hand_release_after", PShape::Scalar, 1, 0.5, 0.0, 10.0, "s",
       "hand: the slack below the threshold this long lets the wall go"},
      {"hand_press", PShape::Scalar, 1, 0.02, 0.0, 0.1, "m",
       "hand: the reach aims this far into the wall, so that the palm arrives pressing"},
      {"hand_approach_gap", PShape::Scalar, 1, 0.04, 0.0, 0.2, "m",
       "hand: the reach's quintic ends this far off the wall; from there the palm goes straight "
       "in at hand_approach_speed (the position task leaves the hand's attitude free, so an edge "
       "of the hand may meet the wall before the palm: docs/hand.md sec. 11)"},
      {"hand_approach_speed", PShape::Scalar, 1, 0.3, 0.01, 5.0, "m/s",
       "hand: the palm's speed along the wall's normal in the approach, that of the touch"},
      {"hand_force", PShape::Scalar, 1, 1.0, 0.0, 1.0, "",
       "hand: off: the palm only touches; on: in contact, QP1's force for the MPC's slack (eqs. "
       "5.12-5.15) enters the ID-QP's dynamics"},
      {"hand_slack_delay", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
       "hand: on: the MPC's slack is fixed to zero over the samples the hand needs to reach the "
       "nearest candidate (N_D, Alg. 1 step 2), so that the slack plans for when it arrives; off: "
       "free from the first sample"},
      {"hand_slack_from", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
       "hand: plan: the hand reads the walk's own MPC solve (which starts from mpc_state_feedback "
       "of the error); measured: a second solve of the period from the measured CoM state, as "
       "the thesis' Alg. 1 plans"},
      {"hand_release_out_of_reach", PShape::Scalar, 1, 1.0, 0.0, 1.0, "",
       "hand: on: in contact, the hand lets go as soon as the arm's inverse kinematics no longer "
       "reaches the held point from the body's pose (walking past it); off: only the slack's "
       "calm or the wall's force gone let go"},
      {"hand_return_time", PShape::Scalar, 1, 0.6, 0.1, 5.0, "s",
       "hand: after letting go, the arm's way back before another reach"},
      {"hand_return", PShape::Scalar, 1, 1.0, 0.0, 1.0, "",
       "hand: how the arm comes back after letting go: posture, the posture task alone; path, "
       "the hand task along a quintic to where the palm was before the reach, in the trunk's frame"},
      {"hand_force_gain", PShape::Scalar, 1, 0.0, 0.0, 10.0, "-",
       "hand: P of eq. 5.21, f = f_c + P (f_c - f_measured)"},
      {"hand_max_force", PShape::Scalar, 1, 150.0, 1.0, 1000.0, "N", "hand: the largest normal force it asks of the wall"},
      {"idqp_min_force", PShape::Scalar, 1, 20.0, 0.0, 1e4, "N",
       "ID-QP: least normal force of a standing sole (keeps the contact the QP assumes)"},
  };
  for (ParamSpec s : idqp) {
    if (s.key == "hand_force" || s.key == "hand_slack_delay" || s.key == "hand_release_out_of_reach") {
      s.choices = {"off", "on"};
    }
    if (s.key == "hand_slack_from") s.choices = {"plan", "measured"};
    if (s.key == "hand_slack_axis") s.choices = {"any", "wall"};
    if (s.key == "hand_return") s.choices = {"posture", "path"};
    if (s.key == "hand_palm_task") s.choices = {"normal", "attitude"};
    specs.push_back(s);
  }
  const std::vector<ParamSpec> mpc = {
      {"mpc_period", PShape::Scalar, 1, 0.1, 0.01, 0.5, "s",
       "MPC: sample period T, also how often it is solved (a multiple of the control period)"},
      {"mpc_samples", PShape::Scalar, 1, 16.0, 2.0, 100.0, "-", "MPC: samples N in the horizon (1.6 s: 16 x 0.1 s)"},
      {"mpc_max_steps", PShape::Scalar, 1, 4.0, 1.0, 10.0, "-",
       "MPC: previewed steps at most (a horizon with more is planned as if the last stood on)"},
      {"mpc_velocity_weight", PShape::Scalar, 1, 1.0, 0.0, 1e6, "s^2/m^2",
       "MPC: alpha, the CoM velocity's tracking of the plan's mean velocity"},
      {"mpc_zmp_weight", PShape::Scalar, 1, 1.0, 1e-6, 1e6, "1/m^2",
       "MPC: beta, the ZMP's centring on its support"},
      {"mpc_jerk_weight", PShape::Scalar, 1, 1e-5, 1e-12, 1e3, "s^6/m^2", "MPC: gamma, the CoM jerk"},
      {"mpc_slack_weight", PShape::Scalar, 1, 1e6, 1.0, 1e12, "1/m^2",
       "MPC: the slack of the ZMP bounds (eq. 5.10); what is not zero, the steps cannot do"},
      {"mpc_step_weight", PShape::Scalar, 1, 1000.0, 0.0, 1e8, "1/m^2",
       "MPC: the pull of each step towards its place in the plan as given (0: Herdt 2010, "
       "steps from the velocity alone)"},
      {"mpc_reach_forward", PShape::Scalar, 1, 0.14, 0.01, 1.0, "m",
       "MPC: the furthest a step lands ahead of the stance sole (our humanoid's longest step "
       "that walks is 0.14 m, docs/walking.md; the gait's reach applies too)"},
      {"mpc_reach_backward", PShape::Scalar, 1, 0.10, 0.0, 1.0, "m", "MPC: the furthest a step lands behind the stance sole"},
      {"mpc_width_min", PShape::Scalar, 1, 0.16, 0.0, 1.0, "m", "MPC: the least width from the stance sole to the landing sole"},
      {"mpc_width_max", PShape::Scalar, 1, 0.32, 0.01, 1.0, "m", "MPC: the largest such width"},
      {"mpc_support_scale", PShape::Scalar, 1, 0.1, 0.01, 1.0, "-",
       "MPC: the one-foot ZMP bounds are the sole scaled by this about its centre (the thesis' "
       "conservative 0.1)"},
      {"mpc_double_support_scale", PShape::Scalar, 1, 0.5, 0.01, 1.0, "-",
       "MPC: the same for the box of both soles while standing"},
      {"mpc_freeze_before", PShape::Scalar, 1, 0.2, 0.0, 5.0, "s",
       "MPC: the step in swing keeps its target from this long before its planned touchdown"},
      {"mpc_state_feedback", PShape::Scalar, 1, 0.3, 0.0, 1.0, "-",
       "MPC: the initial CoM state is reference + this x (measured - reference); 1 solves from "
       "the measured state as the thesis does, which leaves the stabilizer no CoM error to act "
       "on between solves (0.3 recovered 2.5x the impulse forward, docs/mpc.md)"},
      {"mpc_feedback_horizon", PShape::Scalar, 1, 0.6, 0.0, 5.0, "s",
       "MPC: > 0: the measured CoM weighs in (mpc_state_feedback) only while the next step it may "
       "still move lands within this time; 0: always"},
      {"mpc_step_timing", PShape::Scalar, 1, 0.0, 0.0, 1.0, "",
       "MPC: fixed keeps the gait's timing (the thesis); adapt gives the next step that has not "
       "lifted off the longest swing from its own down to mpc_timing_min with which the MPC, from "
       "the measured state, needs at most mpc_timing_slack of slack (docs/mpc.md)"},
      {"mpc_timing_min", PShape::Scalar, 1, 0.5, 0.2, 3.0, "s",
       "MPC, step timing adapt: the quickest swing offered"},
      {"mpc_timing_candidates", PShape::Scalar, 1, 4.0, 2.0, 10.0, "-",
       "MPC, step timing adapt: the swings tried, evenly from the step's own down to mpc_timing_min"},
      {"mpc_timing_slack", PShape::Scalar, 1, 0.005, 0.0, 1.0, "m",
       "MPC, step timing adapt: the slack a swing may need and still be long enough"},
      {"mpc_timing_support_scale", PShape::Scalar, 1, 1.0, 0.01, 1.0, "-",
       "MPC, step timing adapt: the one-foot ZMP bounds of the timing's solves, the sole scaled by "
       "this (1: the whole sole, so that slack means the push cannot be held)"},
      {"recovery_steps", PShape::Scalar, 1, 0.0, 0.0, 10.0, "-",
       "MPC, standing: steps of a recovery walk started when the ankles cannot hold the push "
       "(the measured DCM leaves the soles' box scaled by recovery_dcm_scale); 0: never step"},
      {"recovery_dcm_scale", PShape::Scalar, 1, 0.8, 0.05, 1.0, "-",
       "MPC, standing: the share of the soles' box (about its centre) the DCM may leave before a "
       "recovery walk starts (the ankle-only LQR holds 85-89 % of the capture-point bound)"},
      {"recovery_state_feedback", PShape::Scalar, 1, 1.0, 0.0, 1.0, "-",
       "recovery walk: the MPC's state feedback while it lasts (1: from the measured CoM, as the "
       "thesis; the walk's mpc_state_feedback holds the CoM back with the trunk instead)"},
      {"recovery_shift", PShape::Scalar, 1, 0.15, 0.02, 2.0, "s",
       "recovery walk: the weight's shift onto the stance foot before the first lift-off"},
      {"recovery_single_support", PShape::Scalar, 1, 0.6, 0.2, 3.0, "s", "recovery walk: each swing"},
      {"recovery_double_support", PShape::Scalar, 1, 0.1, 0.0, 1.0, "s",
       "recovery walk: the double support after each step"},
  };
  for (ParamSpec s : mpc) {
    if (s.key == "mpc_samples" || s.key == "mpc_max_steps" || s.key == "recovery_steps" ||
        s.key == "mpc_timing_candidates") {
      s.integer = true;
    }
    if (s.key == "mpc_step_timing") s.choices = {"fixed", "adapt"};
    specs.push_back(s);
  }
  return specs;
}

WalkingControlDef walkingControlDef(const ParamValues& p, int nj) {
  validateParams(walkingParamSpecs(), p, nj);
  WalkingControlDef d;
  d.preview_period = get(p, "preview_period");
  d.preview_horizon = get(p, "preview_horizon");
  d.preview_Qe = get(p, "preview_Qe");
  d.preview_R = get(p, "preview_R");
  d.zmp_offset_S = {get(p, "zmp_offset_x"), get(p, "zmp_offset_y")};
  d.swing_height = get(p, "swing_height");
  d.touchdown_velocity = get(p, "touchdown_velocity");
  d.touchdown_force = get(p, "touchdown_force");
  d.liftoff_force = get(p, "liftoff_force");
  d.touchdown_timeout = get(p, "touchdown_timeout");
  d.min_swing_fraction = get(p, "min_swing_fraction");
  const double poses = get(p, "poses_per_contact");
  d.poses_per_contact = static_cast<int>(std::lround(poses));
  if (poses != d.poses_per_contact || d.poses_per_contact % 2 == 0) {
    throw std::invalid_argument("poses_per_contact must be 1, 3 or 5");
  }
  if (!(d.liftoff_force < d.touchdown_force)) {
    throw std::invalid_argument("liftoff_force must be below touchdown_force (the hysteresis)");
  }
  d.single_support_lean = get(p, "single_support_lean");
  d.double_support_lean = get(p, "double_support_lean");
  d.plan_stances = get(p, "plan_stances") >= 0.5;
  d.blend = get(p, "gain_blend") >= 0.5 ? GainBlend::ViaPd : GainBlend::Direct;
  d.blend_time = get(p, "blend_time");
  d.distribution.cop_length = get(p, "ff_cop_length");
  d.distribution.margin = get(p, "ff_margin");
  d.distribution.friction = get(p, "ff_friction");
  validateContactForceDistributionDef(d.distribution);
  d.planner = get(p, "planner") >= 0.5 ? WalkingPlanner::Mpc : WalkingPlanner::Preview;
  d.stabilizer = get(p, "stabilizer") >= 0.5 ? WalkingStabilizer::IdQp : WalkingStabilizer::Lqr;
  const auto task = [&](const char* w, const char* kp) {
    const double k = get(p, kp);
    return IdQpTask{get(p, w), k, 2.0 * std::sqrt(k)};
  };
  d.idqp = defaultIdQpDef();
  d.idqp.com = task("idqp_com_weight", "idqp_com_kp");
  d.idqp.swing = task("idqp_swing_weight", "idqp_swing_kp");
  d.idqp.base = task("idqp_base_weight", "idqp_base_kp");
  d.idqp.posture = task("idqp_posture_weight", "idqp_posture_kp");
  d.idqp.torso = task("idqp_torso_weight", "idqp_torso_kp");
  d.arm_posture_weight = get(p, "idqp_arm_posture_weight");
  d.hand_torso_weight = get(p, "hand_torso_weight");
  d.idqp.hand = task("idqp_hand_weight", "idqp_hand_kp");
  d.idqp.hand_rotation = task("hand_palm_weight", "hand_palm_kp");
  d.hand_contact = get(p, "hand_contact") >= 0.5;
  d.hand.slack_threshold = get(p, "hand_slack_threshold");
  d.hand.reach_speed = get(p, "hand_reach_speed");
  d.hand.reach_time_min = get(p, "hand_reach_time_min");
  d.hand.release_after = get(p, "hand_release_after");
  d.hand_press = get(p, "hand_press");
  d.hand_approach_gap = get(p, "hand_approach_gap");
  d.hand_approach_speed = get(p, "hand_approach_speed");
  d.hand_palm_tilt = get(p, "hand_palm_tilt");
  d.hand_palm_normal_only = get(p, "hand_palm_task") < 0.5;
  d.hand_force = get(p, "hand_force") >= 0.5;
  d.hand_slack_delay = get(p, "hand_slack_delay") >= 0.5;
  d.hand.return_time = get(p, "hand_return_time");
  d.hand_return_path = get(p, "hand_return") >= 0.5;
  d.hand_measured_slack = get(p, "hand_slack_from") >= 0.5;
  d.hand_slack_along_normal = get(p, "hand_slack_axis") >= 0.5;
  d.hand_release_out_of_reach = get(p, "hand_release_out_of_reach") >= 0.5;
  d.hand_force_gain = get(p, "hand_force_gain");
  d.hand_max_force = get(p, "hand_max_force");
  d.hand_tip_rate = get(p, "hand_tip_rate");
  d.hand_tip_angle = get(p, "hand_tip_angle");
  d.hand_tip_reach = get(p, "hand_tip_reach");
  d.hand_ready_gap = get(p, "hand_ready_gap");
  d.hand_ready_rate = get(p, "hand_ready_rate");
  d.hand_ready_torso_weight = get(p, "hand_ready_torso_weight");
  d.hand_ready_reach = get(p, "hand_ready_reach");
  if (d.hand_contact && (d.planner != WalkingPlanner::Mpc || d.stabilizer != WalkingStabilizer::IdQp)) {
    throw std::invalid_argument("hand_contact: on needs planner: mpc (its slack) and stabilizer: id_qp (its hand task)");
  }
  d.idqp.contact.min_force = get(p, "idqp_min_force");
  d.idqp.contact.margin = get(p, "idqp_cop_margin");
  d.idqp.stance_damping = get(p, "idqp_stance_damping");
  d.idqp.limit_braking = get(p, "idqp_limit_braking");
  d.mpc_period = get(p, "mpc_period");
  d.mpc_samples = static_cast<int>(get(p, "mpc_samples"));
  d.mpc_max_steps = static_cast<int>(get(p, "mpc_max_steps"));
  d.mpc_velocity_weight = get(p, "mpc_velocity_weight");
  d.mpc_zmp_weight = get(p, "mpc_zmp_weight");
  d.mpc_jerk_weight = get(p, "mpc_jerk_weight");
  d.mpc_slack_weight = get(p, "mpc_slack_weight");
  d.mpc_step_weight = get(p, "mpc_step_weight");
  d.mpc_support_scale = get(p, "mpc_support_scale");
  d.mpc_reach.forward = get(p, "mpc_reach_forward");
  d.mpc_reach.backward = get(p, "mpc_reach_backward");
  d.mpc_reach.width_min = get(p, "mpc_width_min");
  d.mpc_reach.width_max = get(p, "mpc_width_max");
  if (!(d.mpc_reach.width_max > d.mpc_reach.width_min)) {
    throw std::invalid_argument("mpc_width_max must be greater than mpc_width_min");
  }
  d.mpc_double_support_scale = get(p, "mpc_double_support_scale");
  d.mpc_freeze_before = get(p, "mpc_freeze_before");
  d.mpc_state_feedback = get(p, "mpc_state_feedback");
  d.mpc_feedback_horizon = get(p, "mpc_feedback_horizon");
  d.mpc_step_timing = get(p, "mpc_step_timing") >= 0.5;
  d.mpc_timing.min_single_support = get(p, "mpc_timing_min");
  d.mpc_timing.candidates = static_cast<int>(get(p, "mpc_timing_candidates"));
  d.mpc_timing.slack_tolerance = get(p, "mpc_timing_slack");
  d.mpc_timing.support_scale = get(p, "mpc_timing_support_scale");
  validateStepTimingDef(d.mpc_timing);
  d.recovery_steps = static_cast<int>(get(p, "recovery_steps"));
  d.recovery_dcm_scale = get(p, "recovery_dcm_scale");
  d.recovery_shift = get(p, "recovery_shift");
  d.recovery_state_feedback = get(p, "recovery_state_feedback");
  d.recovery_single_support = get(p, "recovery_single_support");
  d.recovery_double_support = get(p, "recovery_double_support");
  return d;
}

ParamValues stabilizerParams(const ParamValues& params, int nj) {
  return carryOverParams(lqrParamSpecs(LqrCost::Momentum), params, nj);
}

}  // namespace pushsim::control
