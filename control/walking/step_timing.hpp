#pragma once
// Adapting the timing of the next step to a push (beyond the thesis, which keeps the gait's
// timing; the footstep MPC issue asks for it as an option, measured against fixed timing).
//
// The MPC moves where the next steps land, but with the thesis' 1.0 s single supports a step
// that has not lifted off lands more than a second later, and the DCM diverges about 30 times
// over by then: after a push around the double support the steps cannot help (docs/mpc.md).
// Here, every MPC period, the first step that has not lifted off gets the longest of a few
// single-support durations (from the plan's own down to a minimum, evenly spaced) for which the
// MPC, solved from the measured CoM state, needs no more than `slack_tolerance` of ZMP slack;
// when every duration needs more, the one that needs least. A step once quickened is not slowed
// again (the candidates start at its current duration): while a push is absorbed the slack of
// the longer timing hovers about the tolerance, and the choice flipped between the two. The slack is the MPC's own measure
// of what the steps cannot do (eq. 5.10 with the terminal capture box, footstep_mpc.hpp), so
// the question asked is the thesis' one, "can the steps hold this?", with the step's timing as a
// further discrete decision, enumerated rather than put into the QP (which would make it
// non-convex).
//
// Only a step still on the ground is retimed: its swing is then planned for its new duration
// from lift-off, so no trajectory in flight changes. The rest of the walk moves earlier with it
// (retimeGaitTimeline). The evaluation solves from the measured state with the slack free from
// the first sample, whatever the walk's own solve does, so that the timing answers the push
// even when the walk's plan looks at a fraction of it (mpc_state_feedback, feedback horizon).
//
// Cost: one extra MPC solve per period while no push needs slack, up to `candidates` after a
// push. The workspace is sized for a plan (makeStepTimingWorkspace); chooseStepTiming never
// allocates while the plan keeps its size.
#include <memory>
#include <optional>

#include "control/walking/footstep_mpc.hpp"
#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_timeline.hpp"
#include "control/walking/walking_mpc_planner.hpp"
#include "control/walking/walking_phase.hpp"

namespace pushsim::control {

struct StepTimingDef {
  double min_single_support = 0.5;  // the quickest swing offered [s], > 0
  int candidates = 4;               // durations from the plan's down to the minimum, >= 2
  double slack_tolerance = 0.005;   // slack a timing may need and still count as enough [m], >= 0
  // the one-foot ZMP bounds of the candidates' MPC: the sole scaled by this about its centre,
  // in (0, 1]. 1, the whole sole: slack then means that the robot cannot hold the push with that
  // timing, not merely that the ZMP leaves the walk's conservative box (0.1 x the sole, where
  // every push of a few N s needs slack whatever the timing)
  double support_scale = 1.0;
};

/// @throws std::invalid_argument naming the field (StepTimingDef.min_single_support, ...).
void validateStepTimingDef(const StepTimingDef& def);

/// Scratch for the candidate solves: their MPC (the walk's with the timing's support_scale), a
/// copy of the live plan and its timeline to retime, and an input, workspace and result of their
/// own (the walk's warm start stays the walk's).
struct StepTimingWorkspace {
  std::shared_ptr<const FootstepMpc> design;
  FootstepPlan live;
  GaitTimeline timeline;
  FootstepMpcInput input;
  FootstepMpcWorkspace mpc;
  FootstepMpcResult result;
};

/// @throws std::invalid_argument from makeFootstepMpc, naming the field.
StepTimingWorkspace makeStepTimingWorkspace(const StepTimingDef& def, const FootstepMpcDef& walk_mpc);

/// What the evaluation found.
struct StepTimingChoice {
  int step = -1;                // the plan step it is about; -1: no step to retime
  double single_support = 0.0;  // the duration chosen [s]
  double slack = 0.0;           // the MPC's max slack with it, from the measured state [m]
  double given_slack = 0.0;     // the same with the longest duration tried (the step's current) [m]
  int solves = 0;               // MPC solves spent
};

/// The timing of the first step that has not lifted off (see the header). `given_single_support`
/// is that step's duration in the plan as given [s] (the longest candidate); the walk's `live`
/// plan may already hold another. A step is left alone (step -1) when the feet stay down, every
/// step has lifted off, or the given duration is not above the minimum. No throw; no allocation
/// once `ws` has held plans of this size.
StepTimingChoice chooseStepTiming(const StepTimingDef& def, const WalkingMpcPlanner& planner,
                                  StepTimingWorkspace& ws, const FootstepPlan& nominal,
                                  const FootstepPlan& live, const GaitTimeline& timeline,
                                  const WalkingPhaseState& phase, const WalkingMpcState& state,
                                  const std::optional<WallLine>& wall, double given_single_support);

}  // namespace pushsim::control
