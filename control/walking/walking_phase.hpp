#pragma once
// The walking controller's contact state over a footstep plan (thesis sec. 4.4): which feet
// carry the robot, which step swings, where each foot really stands, and how far the plan's
// clock lags the simulation's. Data plus one plain function per tick, like support_switch.hpp.
//
//   Double --(the plan's single support of step `next_step` begins)--> one foot:
//       the swing foot lifts off now (its reference leaves the ground); the other carries.
//   one foot --(the contact estimator reports the swing foot's touchdown)--> Double:
//       early, on time or late; the landed sole's measured pose becomes its stance pose.
// The plan's clock t_plan = t - plan_delay stops at a planned touchdown that has not happened:
// the swing reference keeps descending (swing_trajectory.hpp) and the ZMP reference waits on
// the stance foot; the delay this adds shifts the rest of the plan. An early touchdown keeps
// the clock: the robot stands in double support, the ZMP reference still on the old stance
// foot until the plan's double support begins.
// A plan that keeps the feet down (FootstepPlan::lift_feet false) stays in Double throughout.
#include <Eigen/Core>
#include <array>

#include "control/walking/contact_estimator.hpp"
#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_timeline.hpp"
#include "control/walking/sole_pose.hpp"
#include "control/walking/support_state.hpp"

namespace pushsim::control {

struct WalkingPhaseState {
  SupportState support = SupportState::Double;
  int next_step = 0;          // the plan step that lifts off next
  int swing_step = -1;        // the step in swing, -1 in double support
  double t_liftoff = 0.0;     // when the swing lifted off [s, simulation clock]
  double t_touchdown_plan = 0.0;  // its planned touchdown [s, plan clock]
  double plan_delay = 0.0;    // t - t_plan [s]
  int phase_hint = 0;         // the timeline phase of the last tick (a search hint)
  SolePose2 stance[2];        // where each foot stands or last stood (left, right)
  ContactEstimatorState contacts;
  // counters, for telemetry and summaries
  int steps_landed = 0;
  int early_touchdowns = 0;
  int late_touchdowns = 0;
  int missing_touchdowns = 0;
  int unexpected_liftoffs = 0;
  double last_landing_error = 0.0;  // horizontal distance of the last landing from its plan [m]
  double max_landing_error = 0.0;   // [m]
};

/// The state before the walk: both feet on their start poses.
WalkingPhaseState initialWalkingPhase(const FootstepPlan& plan);

/// What one tick changed.
struct WalkingPhaseEvents {
  bool liftoff = false;
  bool touchdown = false;
  ContactEvent contact[2];  // the estimator's events, left and right
};

/// One control tick at time t [s] (period dt [s]) with the measured normal forces and the
/// measured sole poses (left, right). No allocation.
WalkingPhaseEvents advanceWalkingPhase(const ContactEstimatorDef& def, const FootstepPlan& plan,
                                       const GaitTimeline& timeline, WalkingPhaseState& state,
                                       double t, double dt, const double f_normal[2],
                                       const SolePose2 measured[2]);

}  // namespace pushsim::control
