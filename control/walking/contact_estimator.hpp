#pragma once
// Per-foot contact state for walking, from the measured normal force and the plan (thesis
// sec. 4.4, CONTROL_NOTES §3): switching contacts on the plan's timing alone destabilizes the
// robot, because the real ground is never met exactly when planned. Data plus one plain update
// function per tick, like support_switch.hpp.
//
// The force decides, with hysteresis and debounce:
//   in contact -> off   the force stays below liftoff_force for debounce_ticks ticks in a row
//   off -> in contact   the force stays above touchdown_force for debounce_ticks ticks in a row
// A force between the two thresholds changes nothing, and a run shorter than debounce_ticks
// is forgotten. A change is dated at the first tick of its run.
//
// The plan says what the change means, and gates one of them:
//   - swing, in contact, not yet lifted:  off -> Liftoff (offset from the planned lift-off)
//   - swing, lifted:  on -> Touchdown, timed against the planned touchdown: OnTime within
//     ontime_tolerance, else Early or Late. Only ticks at or after min_touchdown_fraction of
//     the planned swing count, so the scuff of lift-off is not a landing. An early touchdown is
//     contact at once (the walking controller ends the swing); a late foot stays off until
//     its force says contact (the controller keeps descending the reference).
//   - swing, lifted, still off missing_timeout after the planned touchdown: MissingTouchdown,
//     once per swing
//   - stance, or swing after its touchdown:  off -> UnexpectedLiftoff (the foot lost contact
//     against the plan); on again -> Touchdown with timing Unplanned
//   - unloaded:  off -> no event; on again -> Touchdown with timing Unplanned
// A swing is told apart from the next by its planned lift-off time: replanning may move the
// touchdown of a swing under way (offsets and fractions use the latest plan), not its lift-off.
// Pass Swing as soon as the plan starts unloading the foot, if that is before its lift-off;
// a lift-off then reports a negative offset rather than an unexpected lift-off.
#include "control/walking/sole_pose.hpp"

#include <array>

namespace pushsim::control {

struct ContactEstimatorDef {
  // contact is made above this force [N], > liftoff_force. About a tenth of the 62.5 kg
  // robot's weight: clear of sensor noise, reached within milliseconds of a 0.1 m/s landing
  double touchdown_force = 60.0;
  // contact is lost below this force [N], >= 0. The 40 N gap is the hysteresis band that keeps
  // a lightly loaded foot at the end of double support from chattering
  double liftoff_force = 20.0;
  // ticks in a row beyond a threshold before the flag changes [-], >= 1: 3 ms at 1 kHz, short
  // against the swing, long enough to reject single-sample spikes and impact bounces
  int debounce_ticks = 3;
  // the earliest fraction of the planned swing at which a touchdown is accepted [-], in [0, 1]
  double min_touchdown_fraction = 0.5;
  // |touchdown - planned| up to this is on time [s], >= 0; 20 ms is 2 mm of height at the
  // default 0.1 m/s touchdown velocity (swing_trajectory.hpp)
  double ontime_tolerance = 0.02;
  // a lifted foot still off this long after the planned touchdown is missing its touchdown [s],
  // > ontime_tolerance. 0.3 s is when the default swing reference, descending at 0.1 m/s,
  // reaches its 0.03 m limit below the ground and stops
  double missing_timeout = 0.3;
};

ContactEstimatorDef defaultContactEstimatorDef();

/// @throws std::invalid_argument naming the field (ContactEstimatorDef.touchdown_force, ...)
///   if a value is not finite or out of the range given beside it.
void validateContactEstimatorDef(const ContactEstimatorDef& def);

// Unloaded: the foot stands but the plan puts no weight on it (a foot just landed, before
// the double support shifts the weight onto it): its force can drop below liftoff_force on the
// ground, so losing contact then is no event, and regaining it is a Touchdown (Unplanned)
enum class FootPlanPhase { Stance = 0, Swing = 1, Unloaded = 2 };

/// What the plan expects of one foot at this tick.
struct FootPlan {
  FootPlanPhase phase = FootPlanPhase::Stance;
  double t_liftoff = 0.0;    // planned lift-off of the swing [s] (Swing only)
  double t_touchdown = 0.0;  // planned touchdown of the swing [s] (Swing only), > t_liftoff
};

inline FootPlan stancePlan() { return {}; }
inline FootPlan unloadedPlan() { return {FootPlanPhase::Unloaded, 0.0, 0.0}; }
inline FootPlan swingPlan(double t_liftoff, double t_touchdown) {
  return {FootPlanPhase::Swing, t_liftoff, t_touchdown};
}

enum class ContactEventKind {
  None = 0,
  Liftoff = 1,            // a swing foot left the ground
  Touchdown = 2,          // a foot made contact (see TouchdownTiming)
  MissingTouchdown = 3,   // missing_timeout after the planned touchdown, a swing foot is off
  UnexpectedLiftoff = 4,  // a foot the plan has on the ground lost contact
};

enum class TouchdownTiming {
  OnTime = 0,     // within ontime_tolerance of the planned touchdown
  Early = 1,      // before it
  Late = 2,       // after it
  Unplanned = 3,  // contact regained in stance, or again after the swing's touchdown
};

const char* toString(ContactEventKind kind);
const char* toString(TouchdownTiming timing);

struct ContactEvent {
  ContactEventKind kind = ContactEventKind::None;
  TouchdownTiming timing = TouchdownTiming::OnTime;  // Touchdown only
  // a contact change: the first tick of its debounced run; MissingTouchdown: the tick that
  // reports it [s]
  double t = 0.0;
  // t minus the planned lift-off (Liftoff) or touchdown (Touchdown, MissingTouchdown) [s];
  // NaN where the plan has no time for it (UnexpectedLiftoff, Unplanned touchdowns)
  double offset = 0.0;
};

/// How far the swing under way has got.
enum class SwingProgress {
  Loaded = 0,    // the foot has not left the ground yet
  Airborne = 1,  // it has, and has not landed
  Landed = 2,    // it has touched down
};

/// The estimator's memory for one foot.
struct FootContactState {
  bool in_contact = true;  // the estimate [-]; a robot starts standing
  double t_since = 0.0;    // when in_contact took its value [s]
  int run_ticks = 0;       // ticks in a row beyond the threshold that would change in_contact
  double t_run = 0.0;      // first tick of that run [s]
  bool in_swing = false;   // the last tick's plan was Swing
  double swing_t_liftoff = 0.0;  // planned lift-off of the swing being tracked [s]
  SwingProgress progress = SwingProgress::Loaded;
  bool missing_reported = false;  // MissingTouchdown was reported for this swing
};

struct FootContactStep {
  FootContactState state;
  ContactEvent event;  // at most one per tick
};

/// One control tick at time t [s] for one foot, with its measured normal force [N].
/// Plain function, no allocation.
/// @pre def is valid (validateContactEstimatorDef) and ticks come in increasing t.
/// @throws std::invalid_argument if a Swing plan's times are not finite or
///   t_touchdown <= t_liftoff.
FootContactStep nextFootContact(const ContactEstimatorDef& def, const FootContactState& state,
                                double t, double f_normal, const FootPlan& plan);

struct FootContactInput {
  double f_normal = 0.0;  // measured normal force of the sole [N]
  FootPlan plan;
};

struct ContactEstimatorState {
  std::array<FootContactState, 2> foot;  // indexed by index(Side)
};

/// The per-tick output: each foot's contact flag and its event.
struct ContactEstimate {
  std::array<bool, 2> in_contact{true, true};  // indexed by index(Side)
  std::array<ContactEvent, 2> event;

  bool inContact(Side s) const { return in_contact[index(s)]; }
  const ContactEvent& eventOf(Side s) const { return event[index(s)]; }
};

/// nextFootContact for both feet, updating state in place.
ContactEstimate updateContacts(const ContactEstimatorDef& def, ContactEstimatorState& state,
                               double t, const std::array<FootContactInput, 2>& input);

}  // namespace pushsim::control
