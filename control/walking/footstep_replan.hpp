#pragma once
// New footstep plans for a walk in progress: a gait changed live, or a stop. The steps that
// have lifted off stay exactly as they are (side, target, timing), and the rest of the walk
// comes from a gait def, so that a walking controller can swap the new plan in without its
// phase state, preview or counters noticing (WalkingController::prepareWalkingPlan).
//
// Times are on the plan's clock (t_plan = t - plan_delay, walking_phase.hpp). With k steps
// started (landed, or swinging) out of n:
//   - standing before the walk (k = 0, t_now < t_start), standing after it (k = n, t_now at
//     or past the last step's double support: the final recentring or later), or a plan
//     without steps: a fresh walk from the soles where the feet stand, its weight shift
//     beginning at t_now + kReplanLead; its steps count from 0;
//   - the first weight shift under way (k = 0, t_now >= t_start): the shift carries on if the
//     new def steps off with the same foot, else a fresh walk as above (the ZMP reference
//     returns between the feet at once);
//   - otherwise the walk goes on: steps 0..k-1 kept, the def's steps appended from the soles
//     they leave (the def's start and initial double support do not apply: the walk has
//     begun), the first new step lifting off when step k would have.
// The new def's first foot: as the def says (firstFoot()), except that for auto in place,
// forward and backward walks, which alternate, a continued walk steps off with the foot
// after the last kept step.
//
// The results are not checked for reach or a wall: see checkFootstepPlan.
#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_def.hpp"

namespace pushsim::control {

/// The lead of a fresh walk: from the request to its first weight shift [s].
inline constexpr double kReplanLead = 0.2;

/// The walk `old`, of which `steps_started` steps have lifted off by `t_now` [s, plan clock],
/// continued with the steps of `def` (see the header).
/// @throws std::invalid_argument when def is invalid (validateGaitDef), steps_started is
///   outside 0..old.steps.size(), t_now is not finite, or step steps_started of `old` should
///   already have lifted off at t_now (a stale count).
FootstepPlan replanFootsteps(const FootstepPlan& old, int steps_started, const GaitDef& def,
                             double t_now);

/// Stopping `old`: its started steps and, unless the feet already stand squared up, one
/// closing step that puts the other foot beside the last kept footprint at step_width
/// (def.step_width, or the width of the starting soles), with def's timing. Before any lift-off
/// (the first shift under way) the walk is called off: a plan without steps, the robot stands.
/// @throws std::invalid_argument when the robot is not walking (standing before or after the
///   plan, or a plan without steps), or as replanFootsteps for bad arguments.
FootstepPlan stopFootsteps(const FootstepPlan& old, int steps_started, const GaitDef& def, double t_now);

/// Whether `plan`, with `steps_started` steps started, is walking at t_now [s, plan clock]:
/// past its start and before the last step's double support ends (what stopFootsteps stops).
bool walkingAt(const FootstepPlan& plan, int steps_started, double t_now);

}  // namespace pushsim::control
