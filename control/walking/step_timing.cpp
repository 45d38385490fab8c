#include "control/walking/step_timing.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pushsim::control {

void validateStepTimingDef(const StepTimingDef& def) {
  if (!(std::isfinite(def.min_single_support) && def.min_single_support > 0.0)) {
    throw std::invalid_argument("StepTimingDef.min_single_support: must be finite and > 0, got " +
                                formatNumber(def.min_single_support));
  }
  if (def.candidates < 2) {
    throw std::invalid_argument("StepTimingDef.candidates: must be >= 2, got " + std::to_string(def.candidates));
  }
  if (!(def.support_scale > 0.0 && def.support_scale <= 1.0)) {
    throw std::invalid_argument("StepTimingDef.support_scale: must be in (0, 1], got " + formatNumber(def.support_scale));
  }
  if (!(std::isfinite(def.slack_tolerance) && def.slack_tolerance >= 0.0)) {
    throw std::invalid_argument("StepTimingDef.slack_tolerance: must be finite and >= 0, got " +
                                formatNumber(def.slack_tolerance));
  }
}

StepTimingWorkspace makeStepTimingWorkspace(const StepTimingDef& def, const FootstepMpcDef& walk_mpc) {
  validateStepTimingDef(def);
  FootstepMpcDef d = walk_mpc;
  d.support_scale = def.support_scale;
  auto design = std::make_shared<const FootstepMpc>(makeFootstepMpc(d));
  const FootstepMpc& mpc = *design;
  StepTimingWorkspace ws;
  ws.design = design;
  ws.input = makeFootstepMpcInput(mpc);
  ws.mpc = makeFootstepMpcWorkspace(mpc);
  ws.result = makeFootstepMpcResult(mpc);
  return ws;
}

StepTimingChoice chooseStepTiming(const StepTimingDef& def, const WalkingMpcPlanner& planner,
                                  StepTimingWorkspace& ws, const FootstepPlan& nominal,
                                  const FootstepPlan& live, const GaitTimeline& timeline,
                                  const WalkingPhaseState& phase, const WalkingMpcState& state,
                                  const std::optional<WallLine>& wall, double given_single_support) {
  StepTimingChoice choice;
  const int k = phase.support != SupportState::Double ? phase.swing_step + 1 : phase.next_step;
  if (!live.lift_feet || k < 0 || k >= static_cast<int>(live.steps.size()) ||
      !(given_single_support > def.min_single_support)) {
    return choice;
  }
  choice.step = k;
  choice.single_support = live.steps[static_cast<std::size_t>(k)].single_support;

  // same sizes as the walk's: the copies do not allocate
  ws.live = live;
  ws.timeline = timeline;
  WalkingMpcState measured = state;
  measured.slack_free_samples = 0;
  double best_slack = std::numeric_limits<double>::infinity();
  double best_duration = choice.single_support;
  bool chosen = false;
  // a step once quickened stays at least as quick: the slack of the given timing hovers about
  // the tolerance while the push is absorbed, and the choice would flip back and forth
  const double current = choice.single_support;
  bool first = true;
  for (int c = 0; c < def.candidates && !chosen; ++c) {
    const double s = static_cast<double>(c) / static_cast<double>(def.candidates - 1);
    const double duration = given_single_support + s * (def.min_single_support - given_single_support);
    if (duration > current + 1e-9) continue;
    ws.live.steps[static_cast<std::size_t>(k)].single_support = duration;
    retimeGaitTimeline(ws.live, ws.timeline);  // cannot throw: only a positive duration changed
    FootstepMpcInput& in = ws.input;
    fillWalkingMpcInput(planner, nominal, ws.live, ws.timeline, phase, measured, wall, in);
    for (int a = 0; a < 2; ++a) {
      in.x0_W(0, a) = state.p_WCom(a);
      in.x0_W(1, a) = state.v_WCom(a);
      in.x0_W(2, a) = state.reference.a_WCom(a);
    }
    solveFootstepMpc(*ws.design, in, ws.mpc, ws.result);
    ++choice.solves;
    if (ws.result.status != FootstepMpcStatus::Optimal) continue;
    const double slack = ws.result.max_slack;
    if (first) choice.given_slack = slack;
    first = false;
    // the longest that is enough; else, so far, the one that needs least
    if (slack <= def.slack_tolerance) chosen = true;
    if (chosen || slack < best_slack) {
      best_slack = slack;
      best_duration = duration;
    }
  }
  if (std::isfinite(best_slack)) {
    choice.single_support = best_duration;
    choice.slack = best_slack;
  }
  return choice;
}

}  // namespace pushsim::control
