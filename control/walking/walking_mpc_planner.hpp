#pragma once
// The footstep MPC as the walking controller's planner (thesis sec. 5.3.1, Fig. 5.1's outer
// loop): every MPC period, from the measured CoM, it replans the CoM over the horizon and moves
// the steps that have not landed, inside the reach and the wall clearance; between solves the
// 1 kHz loop reads the first period's cubic.
//
// The schedule comes from the gait timeline on the plan's clock (walking_phase.hpp): sample i
// at t_plan + i T belongs to the foot that carries the weight at t_plan + i T + d, where the
// lookahead d is half of T or of the shortest double support, whichever is less. A sample
// that falls just before a weight transfer (by a millisecond of plan delay, or by where the
// solve falls in the gait) would otherwise pin the ZMP on the foot it is leaving and ask for
// slack the walk does not need; with d, the samples within d before a transfer (all inside
// the double support, where both feet stand) already belong to the landed foot. The foot is:
//   - both soles (kMpcBothSoles) while standing, in the initial double support and in the final
//     one: the weight is between the feet; in the final double support and after it, while the
//     last step has not landed, both feet with that step previewed (mpcBothAfterStep), so that
//     the MPC places the last step with the stance it closes in view;
//   - the stance foot of step s during its single support and the double support after it (the
//     weight passes to the landed foot at the end of that double support, footstep_mpc.hpp):
//     a sole where it stands if the step that placed it has landed, else that previewed step.
// The previewed steps are the plan's steps from the first that has not landed, as many as carry
// a sample, at most max_steps; a sample whose foot would be a step beyond them stays on the last
// previewed one (a horizon that holds more steps than max_steps is planned as if the last
// previewed foot stood on). Their yaws stay the plan's; with step_weight > 0 each is pulled
// towards its place in the nominal plan (the plan as given) shifted by as much as the MPC moved
// the foot it is placed from, so that after a step out of a push the next one closes the
// stance beside it instead of going back to where the plan had it.
//
// The step in swing is frozen `freeze_before` ahead of its planned touchdown (its sole then
// comes down vertically), at the position it has then; a plan whose feet stay down
// (FootstepPlan::lift_feet false) previews no step, its weight shifts between the standing
// soles.
//
// A solve that does not end Optimal is counted and leaves the targets where they are; the CoM
// reference then follows the last optimal plan on (footstepMpcPlanAt) to the end of its
// horizon, and holds its end. The state of the first solve after a failure is the measured one,
// as always.
//
// State and scratch are sized by makeWalkingMpcPlanner(); planWalkingMpc() never allocates.
#include <limits>
#include <memory>

#include "control/walking/footstep_mpc.hpp"
#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_timeline.hpp"
#include "control/walking/walking_phase.hpp"
#include "control/walking/zmp_preview.hpp"

namespace pushsim::control {

struct WalkingMpcPlannerDef {
  FootstepMpcDef mpc;
  double freeze_before = 0.2;  // the step in swing keeps its target from this long before its
                               // planned touchdown [s], >= 0
  // x0 = x_ref + state_feedback (x_measured - x_ref) for the CoM's position and velocity; 1 is
  // the thesis' MPC from the measured state. The acceleration is the reference's [-], in [0, 1]
  double state_feedback = 1.0;
  // > 0: the measured state weighs in only while the next step the MPC may still move lands
  // within this time [s]; later, the MPC starts from its own reference and the stabilizer
  // alone answers the error (a step 1 s away cannot help, docs/mpc.md). 0: always
  double feedback_horizon = 0.0;
};

/// @throws std::invalid_argument naming the field ("WalkingMpcPlannerDef.freeze_before", or the
///   MPC's own "FootstepMpcDef.<field>").
void validateWalkingMpcPlannerDef(const WalkingMpcPlannerDef& def);

struct WalkingMpcPlanner {
  WalkingMpcPlannerDef def;
  std::shared_ptr<const FootstepMpc> mpc;
  FootstepMpcInput input;
  FootstepMpcWorkspace workspace;
  FootstepMpcResult result;   // the last solve
  FootstepMpcResult plan;     // the last Optimal solve: what the reference follows
  bool has_plan = false;
  double t_plan_solved = 0.0;  // simulation time of `plan`'s x0 [s]
  int first_step = 0;          // the plan step of previewed step 0 in the last solve
  // counters
  int solves = 0;
  int failures = 0;            // solves not Optimal
  int consecutive_failures = 0;
  int slack_free_fallbacks = 0;  // solves infeasible with N_D > 0, solved again with N_D = 0
  // the probe (WalkingMpcState::probe_measured): the same period solved from the measured CoM
  // state, for the hand's decisions; its own workspace keeps both warm starts
  FootstepMpcInput probe_input;
  FootstepMpcWorkspace probe_workspace;
  FootstepMpcResult probe;
  bool has_probe = false;  // `probe` is this period's
  int frozen_step = -1;        // the plan step frozen, -1 none
  Eigen::Vector2d frozen_p_W = Eigen::Vector2d::Zero();
};

/// @throws std::invalid_argument from validateWalkingMpcPlannerDef.
WalkingMpcPlanner makeWalkingMpcPlanner(const WalkingMpcPlannerDef& def);

/// What one planning period sees.
struct WalkingMpcState {
  double t = 0.0;       // simulation time [s]
  double t_plan = 0.0;  // the plan's clock [s]
  Eigen::Vector2d p_WCom = Eigen::Vector2d::Zero();  // measured [m]
  Eigen::Vector2d v_WCom = Eigen::Vector2d::Zero();  // measured [m/s]
  ComZmp2 reference;    // the CoM reference now (the last plan's), for the acceleration
  Eigen::Vector2d v_WComRef = Eigen::Vector2d::Zero();  // the MPC's velocity reference [m/s]
  // in [0, 1]: this solve's state feedback, overriding the def's and its feedback_horizon (a
  // recovery walk plans from the measured state); NaN: the def's
  double state_feedback = std::numeric_limits<double>::quiet_NaN();
  // N_D of Alg. 1 step 2: the samples the hand needs to reach the wall, whose slack is fixed to
  // zero (0: the slack is free from the first sample, as without a hand), in [0, N]
  int slack_free_samples = 0;
  // also solve the period from the measured state (state feedback 1), into planner.probe, with
  // N_D = probe_slack_free_samples: the slack of the thesis' Alg. 1, which plans from the
  // measured state. The walk's own plan keeps its state feedback (a walk planned from a
  // quarter of the error tracks better, docs/mpc.md) and hides most of a push from its slack
  bool probe_measured = false;
  int probe_slack_free_samples = 0;
};

/// The MPC input of one period for the walk's state, as planWalkingMpc builds it: the soles, the
/// wall, the velocity reference, the schedule on `timeline`, the previewed steps and the frozen
/// swing step; N_D from state.slack_free_samples; the state x0 is left to the caller. Returns the
/// plan step of previewed step 0. Changes nothing in the planner; no allocation, no throw.
int fillWalkingMpcInput(const WalkingMpcPlanner& planner, const FootstepPlan& nominal, const FootstepPlan& live,
                        const GaitTimeline& timeline, const WalkingPhaseState& phase, const WalkingMpcState& state,
                        const std::optional<WallLine>& wall, FootstepMpcInput& in);

/// One MPC period: builds the schedule for the walk's state, solves, and on success moves the
/// targets of the steps that have not landed in `live` (their yaw and timing stay). A solve
/// infeasible with state.slack_free_samples > 0 (the steps cannot hold the ZMP in its bounds
/// until the hand arrives) is solved again with the slack free from the first sample: the plan
/// then asks the feet and the hand for what they can give, and slack_free_fallbacks counts it.
/// `nominal` is the plan as given (for step_weight); both must have the same steps and `timeline` is
/// theirs. Returns the solve's status. No allocation, no throw.
FootstepMpcStatus planWalkingMpc(WalkingMpcPlanner& planner, const FootstepPlan& nominal,
                                 FootstepPlan& live, const GaitTimeline& timeline,
                                 const WalkingPhaseState& phase, const WalkingMpcState& state,
                                 const std::optional<WallLine>& wall);

/// The CoM reference at simulation time t [s]: the last optimal plan's (its first period's
/// cubic between two solves, further on when solves failed). Before any solve: none
/// (has_plan false) and the caller keeps its own.
ComZmp2 walkingMpcReferenceAt(const WalkingMpcPlanner& planner, double t);

/// The mean velocity of the nominal plan's stance midpoint over [t_plan, t_plan + horizon]
/// [m/s]: the velocity reference of a walk whose steps are given.
Eigen::Vector2d nominalPlanVelocity(const GaitTimeline& timeline, double t_plan, double horizon);

}  // namespace pushsim::control
