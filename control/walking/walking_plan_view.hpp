#pragma once
// What a walking controller publishes of its plan each tick, as plain data, for the renderer,
// the GUI and the log (DESIGN.md: "the Plan is published like Telemetry"). The controller owns
// it and overwrites it in place (sized once, no allocation in a tick); readers copy it between
// ticks.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "control/walking/footstep_plan.hpp"
#include "control/walking/sole_pose.hpp"

namespace pushsim::control {

enum class FootstepStatus {
  Start,    // where a foot stood before the walk
  Done,     // landed
  Current,  // the swing in progress, or the step about to lift off
  Planned,  // later
};

struct PlannedFootstep {
  Side side = Side::Left;
  SolePose2 pose;
  FootstepStatus status = FootstepStatus::Planned;
  double t_touchdown = 0.0;  // planned touchdown [s] on the plan's clock (Start: 0)
};

struct WalkingPlanView {
  std::vector<PlannedFootstep> footsteps;  // the two start soles (left, right), then the steps
  SoleRectangle sole;                      // the contact patch drawn for each footstep [m]
  int current_step = -1;                   // index into the plan's steps; -1 before the first
  // the ZMP reference over the preview window, from now on, sampled every 8 preview periods
  // of `preview_dt` [m]
  std::vector<Eigen::Vector2d> zmp_ref_W;
  double preview_dt = 0.0;                 // [s]
  // how far ahead the preview plans: a replan keeps the steps lifting off within it, as the
  // CoM is already planned on them (footstep_replan.hpp) [s]
  double preview_horizon = 0.0;
  Eigen::Vector3d p_WCom_ref = Eigen::Vector3d::Zero();  // the CoM reference now [m]
  Eigen::Vector2d p_WZmp_ref = Eigen::Vector2d::Zero();  // the ZMP reference now [m]
  bool swinging = false;
  Side swing_side = Side::Left;
  Eigen::Vector3d p_WSwingRef = Eigen::Vector3d::Zero();  // the swing sole's reference now [m]
  double plan_delay = 0.0;  // how far the plan's clock lags the simulation's (late touchdowns) [s]
  std::string phase;        // "double_support", "left_single_support", ...
  std::string gain_set;     // label of the LQR gain set in use
  // the plan in use (immutable, replaced whole by a replan) and how far the walk is through
  // it: a new plan keeps the steps that have lifted off (footstep_replan.hpp)
  std::shared_ptr<const FootstepPlan> plan;
  int steps_started = 0;    // steps that lifted off (landed, or the swing in progress)
  int steps_landed = 0;     // touchdowns since the start, over every plan
  // the touchdowns the walk is to have had once the plan in use is done: those before it
  // began (a new walk counts its steps from 0 again) and its steps
  int steps_planned = 0;
  bool walking = false;     // the plan's clock is between its first shift and its standing end
  int replans = 0;          // plans swapped in since the start
  // the MPC's horizon (planner mpc), from its last optimal solve: the predicted CoM and ZMP at
  // its samples, the previewed steps where it puts them, and the slack of eq. 5.10
  bool mpc = false;
  std::vector<Eigen::Vector2d> mpc_com_W;   // N samples [m]
  std::vector<Eigen::Vector2d> mpc_zmp_W;   // N samples [m]
  std::vector<Eigen::Vector2d> mpc_slack_W; // N samples [m]
  std::vector<PlannedFootstep> mpc_steps;   // the previewed steps (size = how many) [m]
  double mpc_max_slack = 0.0;               // [m]
  int mpc_failures = 0;                     // solves that did not end optimal
};

}  // namespace pushsim::control
