#pragma once
// The phases of a footstep plan laid out in time, for lookups at 1 kHz: which feet stand,
// which swings and how far through its swing, where the weight is shifting from and to, and
// when the next touchdown comes. Built once per plan; every lookup below is allocation-free.
//
// The phases cover the whole time line, in order:
//   standing double support        (-inf, t_start)      step -1, occurrence 0
//   initial double support         [t_start, ...)       step -1
//   step k: single support         swing of steps[k]    step k
//           double support         after touchdown      step k (left out when 0 s long)
//   final double support                                step n = steps.size()
//   standing double support        [end, +inf)          step n, occurrence 0
// so in a double support with step index k the foot that swings next is steps[k + 1].
// A time on a boundary belongs to the later phase.
#include <optional>
#include <string_view>
#include <vector>

#include "control/walking/footstep_plan.hpp"

namespace pushsim::control {

/// Left single support = standing on the left foot while the right one swings.
enum class GaitPhaseType { DoubleSupport, LeftSingleSupport, RightSingleSupport };

/// "double_support", "left_single_support", "right_single_support".
const char* toString(GaitPhaseType type);
std::optional<GaitPhaseType> parseGaitPhaseType(std::string_view name);

/// Whether the foot `side` stands on the ground in a phase of this type.
bool isStance(GaitPhaseType type, Side side);
/// The swinging foot of a single support; none in double support.
std::optional<Side> swingSide(GaitPhaseType type);

/// Which feet carry the weight; in a double support it shifts from one value to another.
enum class WeightBearing { Left, Right, Both };

struct GaitPhase {
  GaitPhaseType type = GaitPhaseType::DoubleSupport;
  double t_begin = 0.0;  // [s]; -inf for the first phase
  double t_end = 0.0;    // [s]; +inf for the last phase
  int step = -1;         // the plan step the phase belongs to (see the table above)
  int occurrence = 0;    // 1-based count of this type among the walking phases so far; 0 for
                         // the two standing phases ("the third left single support" is 3)
  SolePose2 sole[2];     // soles at the phase's start (a swing foot: its lift-off pose)
  SolePose2 sole_end[2]; // soles at the phase's end (a swing foot: its target)
  WeightBearing weight_from = WeightBearing::Both;  // weight at the phase's start...
  WeightBearing weight_to = WeightBearing::Both;    // ...and at its end
  bool standing = false;  // one of the two unbounded phases before and after the walk

  double duration() const { return t_end - t_begin; }  // [s]
};

struct GaitTimeline {
  std::vector<GaitPhase> phases;  // contiguous, in time order; never empty
  double t_start = 0.0;           // the walk's first instant [s]
  double t_end = 0.0;             // the instant the robot stands again [s]
};

/// @throws std::invalid_argument with the first timing finding of checkFootstepTimings, but
/// for NoSteps: a plan without steps gives one standing phase over the whole time line
/// (step -1, t_start = t_end = plan.t_start), a robot that stands.
GaitTimeline makeGaitTimeline(const FootstepPlan& plan);

/// The times of `timeline` rewritten for `plan`, in place and without allocating: the same
/// numbers as makeGaitTimeline(plan), bit for bit, for a plan that differs from the timeline's
/// only in its durations (a step retimed while walking, step_timing.hpp). The phases' soles,
/// steps and occurrences stay.
/// @throws std::invalid_argument when the plan does not have the timeline's phases (another
///   step count, a double support that became 0 s or stopped being 0 s) or a duration is not
///   finite and positive.
void retimeGaitTimeline(const FootstepPlan& plan, GaitTimeline& timeline);

/// The index of the phase containing t (binary search). @pre t is not NaN.
int phaseIndexAt(const GaitTimeline& timeline, double t);

/// The same, walking from `hint` (a previous result, for times that only grow): O(1) per
/// call when t moves by less than a phase. Any hint in range gives the same answer.
int phaseIndexFrom(const GaitTimeline& timeline, int hint, double t);

/// How far t is through the phase, in [0, 1]; 0 for the unbounded standing phases.
double phaseFraction(const GaitPhase& phase, double t);

/// "40 % into the third left single support": {LeftSingleSupport, 0.4, 3}.
struct PhaseTrigger {
  GaitPhaseType type = GaitPhaseType::DoubleSupport;
  double fraction = 0.0;  // in [0, 1]
  int occurrence = 1;     // 1-based, among the walking phases (the standing ones don't count)
};

/// The time of a trigger: t_begin + fraction * duration of that phase [s].
/// @throws std::invalid_argument when the fraction is outside [0, 1], the occurrence < 1, or
/// the gait has fewer phases of the type ("there is no left_single_support 3: the gait has 2").
double resolvePhaseTrigger(const GaitTimeline& timeline, const PhaseTrigger& trigger);

/// Whether the foot stands on the ground at t.
bool inStanceAt(const GaitTimeline& timeline, double t, Side side);

/// The swinging foot at t; none in double support.
std::optional<Side> swingSideAt(const GaitTimeline& timeline, double t);

/// The swing's progress at t in [0, 1] (0 at lift-off); 0 when no foot swings.
double swingProgressAt(const GaitTimeline& timeline, double t);

/// The end of the swing in progress at t, or of the next one; +inf when none is left [s].
/// At a touchdown instant (already double support) it is the following touchdown.
double nextTouchdownAt(const GaitTimeline& timeline, double t);

}  // namespace pushsim::control
