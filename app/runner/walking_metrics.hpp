#pragma once
// How well a walk went, accumulated tick by tick from the walking controller's telemetry and
// the simulator's measurements: the figures of docs/walking.md's tables and summary.json's
// "walking" object. Allocation-free per tick.
#include <Eigen/Core>
#include <vector>

#include "control/controller/controller.hpp"

namespace pushsim::app {

struct WalkingFigures {
  int steps_planned = 0;
  int steps_landed = 0;
  double max_landing_error = 0.0;   // horizontal distance of a landed sole from its plan [m]
  int early_touchdowns = 0, late_touchdowns = 0, missing_touchdowns = 0, unexpected_liftoffs = 0;
  double max_plan_delay = 0.0;      // how far the plan clock was held back for late feet [s]
  // tracking over the walk (from the gait's start to its end, or to a fall)
  int samples = 0;                  // ticks in the walk
  Eigen::Vector2d zmp_rmse = Eigen::Vector2d::Zero();  // measured ZMP - reference, x y [m]
  Eigen::Vector2d com_rmse = Eigen::Vector2d::Zero();  // measured CoM - reference, x y [m]
  double zmp_rmse_norm = 0.0;       // sqrt(mean |e|^2) of the horizontal ZMP error [m]
  double max_ik_residual = 0.0;
  int feedforward_fallbacks = 0;    // ticks whose force split was not the exact QP
  // largest per-tick change of any desired joint torque within `switch_window` of a change
  // of support (lift-off or touchdown), and away from them [N m]
  double max_torque_jump_at_switch = 0.0;
  double max_torque_jump_elsewhere = 0.0;
  int contact_changes = 0;
  // planner mpc: its largest slack (eq. 5.10), the solves that did not end optimal, and the
  // recovery walks it started from standing
  bool mpc = false;
  double max_mpc_slack = 0.0;  // [m]
  int mpc_failures = 0;
  int recovery_walks = 0;
  int retimed_steps = 0;  // mpc_step_timing adapt: the swings it shortened or lengthened again
  // stabilizer id_qp: the ticks the LQR library stood in for a failed solve
  bool id_qp = false;
  int idqp_fallbacks = 0;
  // hand_contact: the reaches begun and each contact made, in order (the first
  // kMaxHandContacts; hand_contacts_made counts them all)
  struct HandContact {
    int point = -1;          // index into the scenario's contact points
    double start = 0.0;      // when the wall's force said contact [s]
    double end = -1.0;       // when the hand let go, -1: still on the wall at the end [s]
    double peak_force = 0.0; // the wall's largest force on the hand meanwhile [N]
    double peak_force_ref = 0.0;  // the largest force asked of the wall meanwhile [N]
    // why it let go: "calm" (the slack), "off_the_wall" (the wall's force gone), "out_of_reach"
    // (the body walked past the point); empty while still on the wall or when the controller
    // does not say
    const char* ended_by = "";
  };
  static constexpr int kMaxHandContacts = 64;
  bool hand = false;
  int hand_reaches = 0;
  int hand_contacts_made = 0;
  std::vector<HandContact> hand_contacts;
};

class WalkingMetrics {
 public:
  /// @pre the controller publishes the walking telemetry and its plan (walkingPlan()).
  /// The ticks while its plan view says `walking` count in the tracking figures, and the
  /// steps planned are those of the plan in use, so a live replan counts as it walks.
  /// @throws std::invalid_argument if a signal or the plan view is missing.
  WalkingMetrics(const control::Controller& controller, int nj, double dt, double switch_window = 0.03);

  /// After each tick: the time at its end [s], the desired torque [N m], the measured ZMP
  /// (NaN without ground contact) and CoM [m].
  void add(double t, const Eigen::VectorXd& tau_desired, const Eigen::Vector3d& p_WZmp,
           const Eigen::Vector3d& p_WCom);

  /// The figures so far (the last jumps still waiting for a switch count as "elsewhere").
  WalkingFigures figures() const;

 private:
  void addHand(double t, const Eigen::VectorXd& v);

  const control::Controller* controller_;
  const control::Telemetry* tm_;
  int sig_support_, sig_zmp_x_, sig_zmp_y_, sig_com_x_, sig_com_y_, sig_ik_, sig_ff_;
  int sig_landed_, sig_landing_, sig_early_, sig_late_, sig_missing_, sig_unexpected_, sig_delay_;
  int sig_mpc_status_ = -1, sig_mpc_slack_ = -1, sig_mpc_failures_ = -1, sig_recoveries_ = -1, sig_retimed_ = -1,
      sig_idqp_fallbacks_ = -1, sig_hand_phase_ = -1, sig_hand_contact_ = -1, sig_hand_force_ = -1,
      sig_hand_force_ref_ = -1, sig_hand_let_go_ = -1;
  double last_hand_phase_ = 0.0;
  WalkingFigures f_;
  Eigen::Vector2d zmp_sq_ = Eigen::Vector2d::Zero(), com_sq_ = Eigen::Vector2d::Zero();
  int zmp_samples_ = 0;  // ticks with a measured ZMP
  Eigen::VectorXd tau_last_;
  bool have_last_ = false;
  double last_support_ = 0.0;
  double t_switch_ = -1.0;
  double window_;
  // the jumps of the last switch_window seconds not yet classified, a ring
  std::vector<double> pending_jump_, pending_t_;
  int pending_first_ = 0, pending_count_ = 0;
};

}  // namespace pushsim::app
