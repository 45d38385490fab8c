#pragma once
// New footstep plans for a walk in progress: a gait changed live, or a stop. The steps that
// have lifted off stay exactly as they are (side, target, timing), and the rest of the walk
// comes from a gait def, so that a walking controller can swap the new plan in without its
// phase state, preview or counters noticing (WalkingController::prepareWalkingPlan).
//
// Times are on the plan's clock (t_plan = t - plan_delay, walking_phase.hpp). A walking
// controller's ZMP preview (zmp_preview.hpp) has already planned the CoM on the reference of
// its whole window, and its jerk answers a change inside the window at once: a step that lands
// elsewhere 0.5 s ahead moved the cart-table's ZMP by 0.7 m within 10 ms, and the robot fell
// (walk_in_place, a stop at 2.0 s). So a new plan keeps, besides the steps that have lifted
// off, every step that lifts off within `commit_horizon` [s] from t_now (the preview's window:
// SimLoop passes the controller's), and the new gait enters the window at its far end, where
// the preview gains are small (a walking controller refuses a plan whose change would move the
// cart-table's ZMP by more than a few centimetres at once). With k steps kept out of n:
//   - standing before the walk (no step started, t_now < t_start), after it (every step
//     started and t_now at or past the last step's double support: the final recentring or
//     later), or a plan without steps: a fresh walk from the soles where the feet stand, its
//     weight shift beginning at t_now + kReplanLead; its steps count from 0. In the final
//     recentring the reference would return between the feet at once (the controller refuses
//     that until the recentring is nearly over);
//   - the first weight shift under way, nothing committed yet and a def that steps off with
//     the other foot: a fresh walk as above (the reference returns between the feet);
//   - otherwise the walk goes on: steps 0..k-1 kept, the def's steps appended from the soles
//     they leave (the def's start and initial double support do not apply: the walk has
//     begun), the first new step lifting off when step k would have.
// The new def's first foot: as the def says (firstFoot()), except that for auto in place,
// forward and backward walks, which alternate, a continued walk steps off with the foot
// after the last kept step. A continued walk keeps `old`'s lift_feet: a def that lifts
// differently (GaitDef::lift) is an error until the robot stands.
//
// The results are not checked for reach or a wall: see checkFootstepPlan.
#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_def.hpp"

namespace pushsim::control {

/// The lead of a fresh walk: from the request to its first weight shift [s]. Its shift enters
/// the preview's window this far ahead; the preview's answer moves the cart-table's ZMP by
/// 0.01 m at 1.0 s, 0.1 m at 0.5 s (the shipped walk_in_place.yaml's start, at t = 0).
inline constexpr double kReplanLead = 1.0;

/// The walk `old`, of which `steps_started` steps have lifted off by `t_now` [s, plan clock],
/// continued with the steps of `def`; the steps lifting off before t_now + commit_horizon [s]
/// stay too (see the header).
/// @throws std::invalid_argument when def is invalid (validateGaitDef), steps_started is
///   outside 0..old.steps.size(), t_now is not finite, commit_horizon is negative or not
///   finite, step steps_started of `old` should already have lifted off at t_now (a stale
///   count), or a continued walk would change lift_feet.
FootstepPlan replanFootsteps(const FootstepPlan& old, int steps_started, const GaitDef& def,
                             double t_now, double commit_horizon = 0.0);

/// Stopping `old`: its started steps and those lifting off before t_now + commit_horizon [s],
/// then one closing step that puts the other foot beside the last kept footprint at step_width
/// (def.step_width, or the width of the starting soles) with def's timing; in place that is a
/// step where the foot stands. When every step of `old` is kept and its feet end squared up,
/// `old` itself.
/// @throws std::invalid_argument when the robot is not walking (standing before or after the
///   plan, or a plan without steps), or as replanFootsteps for bad arguments.
FootstepPlan stopFootsteps(const FootstepPlan& old, int steps_started, const GaitDef& def, double t_now,
                           double commit_horizon = 0.0);

/// Whether `plan`, with `steps_started` steps started, is walking at t_now [s, plan clock]:
/// past its start and before the last step's double support ends (what stopFootsteps stops).
bool walkingAt(const FootstepPlan& plan, int steps_started, double t_now);

}  // namespace pushsim::control
