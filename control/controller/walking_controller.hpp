#pragma once
// `walking_lqr`: walking by the layers of thesis Fig. 4.4, each a plain unit of
// control/walking, wired here in the order of one tick:
//   contact state   walking_phase: the plan's timing, the contact estimator on the measured
//                   foot forces, the plan's clock held for a late touchdown
//   plan            zmp_reference + zmp_preview at the declared preview period: the CoM
//                   whose cart-table ZMP follows the footsteps (Kajita 2003, eqs. 4.8-4.10)
//   reference       walking_targets + whole_body_ik: q_ref, v_ref, a_ref of the CoM, the
//                   soles (swing_trajectory) and the base; feedforward_torque: inverse
//                   dynamics with the contact forces split by a QP in double support
//   stabilize       gain_library: the LQR designed for the contact state at the nearest pose,
//                       tau = tau_ff - K [q [-] q_ref; v - v_ref]                      (3.20)
//                   blended from the previous set on a change (direct, or via the
//                   independent-joint PD as in the thesis)
//   guard           foot_guards of the set's supports (contact wrench guard, CoP clamp)
// and publishes its plan (walking_plan_view.hpp) beside the scalar telemetry.
//
// The footsteps come from the context (the scenario's gait section); without one the robot
// stands. Parameters: walking_params.hpp. Live tuning redesigns the gain library and the
// preview on any thread and swaps them in between two ticks; the walk's state carries on.
#include <limits>
#include <memory>
#include <vector>

#include "control/controller/controller.hpp"
#include "control/hand/arm_reach.hpp"
#include "control/hand/contact_selection.hpp"
#include "control/hand/hand_phase.hpp"
#include "control/controller/foot_guards.hpp"
#include "control/controller/gain_library.hpp"
#include "control/controller/pd_diag_controller.hpp"
#include "control/controller/walking_params.hpp"
#include "control/lqr/lqr_law.hpp"
#include "control/walking/contact_estimator.hpp"
#include "control/walking/feedforward_torque.hpp"
#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_timeline.hpp"
#include "control/walking/step_timing.hpp"
#include "control/walking/walking_phase.hpp"
#include "control/walking/walking_plan_view.hpp"
#include "control/walking/swing_retarget.hpp"
#include "control/walking/walking_mpc_planner.hpp"
#include "control/walking/walking_targets.hpp"
#include "control/walking/whole_body_ik.hpp"
#include "control/walking/zmp_preview.hpp"
#include "control/walking/zmp_reference.hpp"

namespace pushsim::control {

/// Everything the controller is built from that parameters decide; immutable once made.
struct WalkingDesign {
  WalkingControlDef def;
  std::shared_ptr<const GainLibrary> library;
  std::vector<PdDiagGains> pd;  // per set: its independent-joint PD (gain_blend via_pd)
  ZmpPreviewGains preview;
  int preview_ticks = 5;        // control ticks per preview period
  ZmpReferenceDef zmp;
  ContactEstimatorDef contacts;
  WalkingTargetsDef targets;
  // planner mpc: the MPC's def and how many control ticks a period is
  std::optional<WalkingMpcPlannerDef> mpc;
  int mpc_ticks = 100;
};

/// Designs everything (the gain library takes most of it, spread over the cores).
/// @throws std::invalid_argument on bad parameters or a failed design, naming it.
std::shared_ptr<const WalkingDesign> makeWalkingDesign(const ControllerContext& ctx,
                                                       const ParamValues& params);

class WalkingController final : public Controller {
 public:
  static std::vector<ParamSpec> paramSpecs() { return walkingParamSpecs(); }
  /// @throws std::invalid_argument on bad parameters, a failed design, or a posture that
  ///   does not stand on both feet.
  WalkingController(const ControllerContext& ctx, const ParamValues& params);

  std::string_view type() const override { return "walking_lqr"; }
  ParamUpdate prepareParams(const ParamValues& params) const override;
  void step(const Sensors& sensors, Command& cmd) override;
  const Telemetry& telemetry() const override { return telemetry_; }
  const WalkingPlanView* walkingPlan() const override { return &view_; }
  GainsInUse gainsInUse() const override;
  /// A plan agrees with the walk so far when it keeps every step that has lifted off (side
  /// and target pose, to 1e-9 m and rad) with the timing up to now (the same phase at the
  /// plan's clock, beginning and ending at the same times), and starts from the same soles;
  /// or, when nothing swings and every step of the plan in use has landed (or none has lifted
  /// off), when it is a new walk from the soles where the feet stand that has not begun yet
  /// (its steps count from 0 again). And the ZMP preview must be able to take it: its jerk
  /// answers a change of the reference inside its window at once, and the change may move the
  /// cart-table's ZMP by kMaxReplanZmpJump at most (estimated over one preview period,
  /// h/g T |du|; it matched the simulated jumps of walk_in_place from 0.01 to 1.1 m). The phase
  /// state, the preview and the counters carry on. @throws std::invalid_argument with the
  /// first disagreement, or on a null plan or one with bad timings.
  ParamUpdate prepareWalkingPlan(std::shared_ptr<const FootstepPlan> plan) const override;

  /// The largest move of the cart-table's ZMP a new plan may ask of the preview at once [m]:
  /// well inside a sole (0.10 m wide), and above the 0.01 m of a new walk started 1 s ahead.
  static constexpr double kMaxReplanZmpJump = 0.05;

  const WalkingDesign& design() const { return *design_; }
  const WalkingPhaseState& phase() const { return phase_; }
  /// The plan as given (the scenario's, a replan's or a recovery walk's).
  const FootstepPlan& plan() const { return *plan_; }
  /// The plan the walk follows: the given one with the steps the MPC moved (the given one
  /// with the preview).
  const FootstepPlan& livePlan() const { return live_; }
  /// The MPC planner (planner mpc), else nullptr.
  const WalkingMpcPlanner* mpcPlanner() const { return planner_.get(); }
  const GaitTimeline& timeline() const { return timeline_; }
  /// The gain set in use (index into design().library->sets).
  int gainSet() const { return set_; }
  const Eigen::VectorXd& qRef() const { return q_ref_; }
  const Eigen::VectorXd& vRef() const { return v_ref_; }
  const Eigen::VectorXd& feedforwardTorque() const { return tau_ff_; }

 private:
  void install(std::shared_ptr<const WalkingDesign> design);
  void usePlan(std::shared_ptr<const FootstepPlan> plan, GaitTimeline timeline, bool restart);
  // how a new timeline changes the preview's window at t_plan: from when, and the move of the
  // cart-table's ZMP the preview's answer would make over its first period [s, m]
  struct ReferenceChange {
    double t_first = std::numeric_limits<double>::infinity();
    double zmp_jump = 0.0;
  };
  ReferenceChange referenceChange(const GaitTimeline& timeline, double t_plan) const;
  void planFootstepsView();
  int stepsStarted() const;
  void givenTimings();
  void measureSoles(const Sensors& s);
  void landed(Side side);
  void stabilize(const Sensors& s, Eigen::VectorXd& tau);
  void planMpc(const Sensors& s, double t_plan);
  void adaptStepTiming(const WalkingMpcState& st);
  bool standingStill(double t_plan) const;
  void publishMpcPlan();
  bool readsContactReach() const override { return hand_side_ >= 0; }
  void checkRecovery(const Sensors& s, double t_plan);
  void stepHand(const Sensors& s);
  void refreshHandCandidates(const Sensors& s);
  int handSlackDelay(double t) const;
  const FootstepMpcResult& handPlan() const;
  double handSlack(const FootstepMpcResult& plan) const;
  void measureTrunkTip(const Sensors& s);
  int selectHandContact();
  void handReference(const Sensors& s);
  void updateHandReady(const Sensors& s);
  int nearestHandCandidate() const;
  void startRecovery(double t_plan, const Eigen::Vector2d& dcm_W);
  void publish(const Sensors& s);

  ControllerContext ctx_;
  const Model& model_;
  std::shared_ptr<const FootstepPlan> plan_;
  FootstepPlan live_;  // *plan_ with the steps the MPC moved
  GaitTimeline timeline_;
  std::shared_ptr<const WalkingDesign> design_;
  long tick_ = 0;
  double t_next_ = 0.0;  // the time of the next tick, for a replan between ticks [s]
  // contact state
  WalkingPhaseState phase_;
  Data data_;  // kinematics of the sensed state
  SolePose2 measured_[2];
  // plan
  ZmpPreviewState preview_;
  Eigen::Matrix2Xd zmp_window_;
  long preview_tick_ = 0;  // tick of the last preview step
  ComZmp2 com_;
  // planner mpc
  std::unique_ptr<WalkingMpcPlanner> planner_;
  long mpc_tick_ = 0;       // tick of the last solve
  bool solve_now_ = true;   // a new planner or plan: solve at the next tick
  SwingRetarget retarget_;
  int recoveries_ = 0;
  bool recovering_ = false;  // a recovery walk is under way (its MPC plans from the measured state)
  int landed_before_plan_ = 0;  // touchdowns before the plan in use began (a new walk)
  // mpc_step_timing adapt: the candidates' scratch, each step's single support in the plan as
  // given (the longest candidate), the last choice, and the changes made
  std::unique_ptr<StepTimingWorkspace> timing_ws_;
  std::vector<double> given_single_support_;
  StepTimingChoice timing_;
  int retimed_steps_ = 0;
  // stabilizer id_qp
  std::unique_ptr<IdQpModel> idqp_model_;
  std::unique_ptr<IdQpWorkspace> idqp_ws_;
  IdQpResult idqp_result_;
  IdQpReferences idqp_refs_;
  IdQpStatus idqp_status_ = IdQpStatus::Ok;
  int idqp_fallbacks_ = 0;  // ticks the LQR library stood in for a failed solve
  // hand_contact: the hand on the wall's side, its phases and its reach (a quintic to the
  // point hand_press into the wall)
  int hand_side_ = -1;       // 0 left, 1 right; -1: no hand
  int hand_frame_ = -1;
  int hand_trunk_frame_ = -1;  // the arm returns to its rest in this frame, -1: to the posture
  Eigen::Vector3d hand_p_TrunkRest_ = Eigen::Vector3d::Zero();  // the palm before the reach [m]
  HandPhaseState hand_;
  std::vector<HandCandidate> hand_candidates_;
  // the contact selection of eqs. 5.19-5.20 over the reachable candidates when a reach starts:
  // the candidates' friction pyramids, the MPC samples that ask for slack, the result
  std::vector<ContactCandidate> hand_pyramids_;
  std::vector<HorizonStep> hand_steps_;
  ContactSelection hand_selection_;
  Eigen::Vector3d hand_p0_ = Eigen::Vector3d::Zero(), hand_goal_ = Eigen::Vector3d::Zero();
  double hand_t0_ = 0.0, hand_T_ = 0.2;
  Eigen::Vector3d hand_normal_W_ = Eigen::Vector3d::UnitY();  // the reached point's, out of the wall
  double hand_approach_ = 0.0;  // the straight approach after the quintic [m], 0: none
  // the palm's attitude over the reach: from hand_quat_W0_ (at the reach's start) by the
  // rotation vector hand_turn_W_ (world axes [rad]) along the reach's quintic, to the attitude
  // whose palm normal (the hand frame's z) points into the wall
  Eigen::Quaterniond hand_quat_W0_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d hand_turn_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_p_W_ = Eigen::Vector3d::Zero();  // the palm, measured with the soles [m]
  Eigen::Vector3d hand_normal_P_W_ = Eigen::Vector3d::UnitZ();  // the palm's normal, world axes
  int hand_contacts_ = 0;    // contacts made
  Eigen::Vector3d hand_f_W_ = Eigen::Vector3d::Zero();  // QP1's force for the slack [N]
  Eigen::Quaterniond q_BaseTorso_ = Eigen::Quaterniond::Identity();  // the chest in the pelvis, standing
  double hand_slack_ = 0.0;  // the slack of the last period's decision [m]
  // the trunk tipping towards the wall, measured each period (hand_tip_rate / hand_tip_angle):
  // TrunkTip's rate, positive while its top moves towards the wall [1/s], and its z axis' lean
  // towards the wall from upright [rad]
  double trunk_tip_rate_ = 0.0;
  double trunk_tip_angle_ = 0.0;
  int hand_let_go_ = 0;      // why the hand last let go: 0 not yet, 1 calm, 2 off the wall, 3 out of reach
  // in contact, does the arm still reach the held point? Its chain from the trunk, and a Data
  // of its own for the inverse kinematics (hand_reach_data_ null: no trunk frame, never asked)
  ArmChain hand_arm_;
  std::unique_ptr<Data> hand_reach_data_;
  double hand_force_peak_ = 0.0;  // the wall's largest normal force on the hand since the last period [N]
  // the palm held out to the wall while idle (hand_ready_gap): the point it is held at, off the
  // nearest candidate it reaches, and the filtered reference that goes there [m], [m/s]
  bool hand_ready_on_ = false;  // the filter runs (from the palm's place when it started)
  Eigen::Vector3d hand_ready_target_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_ready_p_W_ = Eigen::Vector3d::Zero(), hand_ready_v_W_ = Eigen::Vector3d::Zero();
  double hand_ready_t_ = 0.0;  // the filter's last step [s]
  // reference
  WholeBodyTargets targets_;
  SwingReference swing_;
  WholeBodyIkModel ik_;
  WholeBodyIkDef ik_def_;
  WholeBodyIkData ik_ws_;
  WholeBodyIkResult ik_result_;
  Eigen::VectorXd q_ref_, v_ref_, a_ref_;
  FeedforwardModel ff_;
  FeedforwardData ff_ws_;
  FeedforwardStatus ff_status_ = FeedforwardStatus::Ok;
  Eigen::VectorXd tau_ff_;
  // stabilizer: per gain set its guards (the stance soles' poses follow the landings) and
  // their scratch
  int set_ = -1;
  int blend_from_ = -1;
  double t_blend_ = 0.0;
  double blend_weight_ = 1.0;  // of the current set's law [0, 1]
  std::vector<CopGuard> cop_guards_;
  std::vector<ContactWrenchGuard> wrench_guards_;
  std::vector<std::unique_ptr<ContactWrenchGuardData>> wrench_data_;
  FootGuardsState guards_state_[3];  // per SupportState
  FootGuardsOutcome guarded_;
  LqrLawWorkspace law_ws_;
  Eigen::VectorXd tau_old_;
  // published
  WalkingPlanView view_;
  Telemetry telemetry_;
  struct Signals {
    int support, gain_set, blend, zmp_ref_x, zmp_ref_y, zmp_cart_x, zmp_cart_y, com_ref_x,
        com_ref_y, com_ref_z, swing_x, swing_y, swing_z, plan_delay, steps, landing_error,
        max_landing_error, early, late, missing, unexpected_liftoffs, ik_residual, ik_iterations,
        ff_status, ff_zmp_x, ff_zmp_y, wrench, clamps, feedback, updates, mpc_status, mpc_slack,
        mpc_iterations, mpc_failures, mpc_steps, mpc_step_x, mpc_step_y, recoveries, hand_phase,
        hand_contact, hand_force, hand_force_ref, hand_contacts, hand_force_x, hand_force_y,
        hand_force_z, hand_force_ref_x, hand_force_ref_y, hand_force_ref_z, hand_slack_free, hand_slack, hand_y, hand_ref_y, hand_palm_tilt, hand_let_go, hand_tip_rate, hand_tip_angle,
        mpc_slack_free_fallbacks, idqp_status, idqp_iterations, idqp_fallbacks, idqp_limits_active, idqp_limits_relaxed, step_timing,
        step_timing_slack, retimed_steps;
  } sig_{};
  int updates_ = 0;
  int replans_ = 0;
};

}  // namespace pushsim::control
