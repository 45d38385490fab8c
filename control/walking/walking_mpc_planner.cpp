#include "control/walking/walking_mpc_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

// the foot that carries the weight at a sample in phase p (header): kMpcBothSoles, a standing
// sole, or the previewed step j = (the plan step that placed it) - first
int carrierOf(const FootstepPlan& plan, const GaitPhase& p, int first, bool previews, int max_steps) {
  const int n = static_cast<int>(plan.steps.size());
  if (p.step < 0) return kMpcBothSoles;
  if (p.step >= n) {
    // after the walk: both soles; while the last step has not landed, both feet with that
    // step previewed, so that the MPC places it (header)
    const int j = n - 1 - first;
    return previews && j >= 0 && j < max_steps ? mpcBothAfterStep(j) : kMpcBothSoles;
  }
  const Side stance = otherSide(plan.steps[static_cast<std::size_t>(p.step)].side);
  int placer = p.step - 1;
  while (placer >= 0 && plan.steps[static_cast<std::size_t>(placer)].side != stance) --placer;
  if (!previews || placer < first) return mpcSole(stance);
  return placer - first;
}

}  // namespace

void validateWalkingMpcPlannerDef(const WalkingMpcPlannerDef& def) {
  validateFootstepMpcDef(def.mpc);
  if (!(std::isfinite(def.freeze_before) && def.freeze_before >= 0.0)) {
    throw std::invalid_argument("WalkingMpcPlannerDef.freeze_before: must be finite and >= 0, got " +
                                formatNumber(def.freeze_before));
  }
  if (!(def.state_feedback >= 0.0 && def.state_feedback <= 1.0)) {
    throw std::invalid_argument("WalkingMpcPlannerDef.state_feedback: must be in [0, 1], got " +
                                formatNumber(def.state_feedback));
  }
}

WalkingMpcPlanner makeWalkingMpcPlanner(const WalkingMpcPlannerDef& def) {
  validateWalkingMpcPlannerDef(def);
  WalkingMpcPlanner p;
  p.def = def;
  auto mpc = std::make_shared<FootstepMpc>(makeFootstepMpc(def.mpc));
  p.input = makeFootstepMpcInput(*mpc);
  p.workspace = makeFootstepMpcWorkspace(*mpc);
  p.result = makeFootstepMpcResult(*mpc);
  p.plan = makeFootstepMpcResult(*mpc);
  p.probe_input = makeFootstepMpcInput(*mpc);
  p.probe_workspace = makeFootstepMpcWorkspace(*mpc);
  p.probe = makeFootstepMpcResult(*mpc);
  p.mpc = std::move(mpc);
  return p;
}

int fillWalkingMpcInput(const WalkingMpcPlanner& planner, const FootstepPlan& nominal, const FootstepPlan& live,
                        const GaitTimeline& timeline, const WalkingPhaseState& phase, const WalkingMpcState& state,
                        const std::optional<WallLine>& wall, FootstepMpcInput& in) {
  const FootstepMpc& mpc = *planner.mpc;
  const int N = mpc.def.samples;
  const int M = mpc.def.max_steps;
  const double T = mpc.def.period;
  const bool previews = live.lift_feet && M > 0;
  const int first = phase.support != SupportState::Double ? phase.swing_step : phase.next_step;

  in.t = state.t;
  in.v_WComRef = state.v_WComRef;
  in.sole[0] = phase.stance[0];
  in.sole[1] = phase.stance[1];
  in.wall = wall;
  in.fixed_slack_samples = std::clamp(state.slack_free_samples, 0, N);
  in.warm_start = true;

  // the schedule: each sample takes the carrier of a moment a little after it (header)
  double lookahead = 0.5 * T;
  for (const Footstep& step : live.steps) lookahead = std::min(lookahead, 0.5 * step.double_support);
  int m = 0;
  int hint = phase.phase_hint;
  for (int k = 0; k < N; ++k) {
    const double ts = state.t_plan + (k + 1) * T + lookahead;
    hint = phaseIndexFrom(timeline, hint, ts);
    int c = carrierOf(live, timeline.phases[static_cast<std::size_t>(hint)], first, previews, M);
    if (c >= M) c = M - 1;
    in.support(k) = c;
    m = std::max(m, c <= mpcBothAfterStep(0) ? mpcBothAfterStep(0) - c + 1 : c + 1);
  }
  in.num_steps = m;
  for (int j = 0; j < m; ++j) {
    const int i = first + j;
    const Footstep& step = live.steps[static_cast<std::size_t>(i)];
    FootstepMpcStep& st = in.steps[static_cast<std::size_t>(j)];
    st.side = step.side;
    st.yaw = step.target.yaw;
    st.id = i;
    // from where the stance foot of its swing stands: placed by an earlier previewed step, or
    // a sole on the ground
    const Side stance = otherSide(step.side);
    int placer = i - 1;
    while (placer >= 0 && live.steps[static_cast<std::size_t>(placer)].side != stance) --placer;
    st.reach_from = placer >= first ? placer - first : mpcSole(stance);
    // its nominal place, moved as far as the foot it is placed from was moved: after a step
    // out of a push the next one closes the stance beside it, not where the plan had it
    st.p_WRef = nominal.steps[static_cast<std::size_t>(i)].target.p_W;
    if (placer >= 0) {
      const std::size_t q = static_cast<std::size_t>(placer);
      st.p_WRef += live.steps[q].target.p_W - nominal.steps[q].target.p_W;
    }
  }

  // the step in swing keeps its target once it is about to come down: where it was when the
  // planner froze it, or where it is now if this is the period that freezes it
  in.frozen_first_step_p_W.reset();
  if (m > 0 && phase.support != SupportState::Double &&
      state.t_plan >= phase.t_touchdown_plan - planner.def.freeze_before) {
    in.frozen_first_step_p_W = planner.frozen_step == first
                                   ? planner.frozen_p_W
                                   : Eigen::Vector2d(live.steps[static_cast<std::size_t>(first)].target.p_W);
  }
  return first;
}

FootstepMpcStatus planWalkingMpc(WalkingMpcPlanner& planner, const FootstepPlan& nominal,
                                 FootstepPlan& live, const GaitTimeline& timeline,
                                 const WalkingPhaseState& phase, const WalkingMpcState& state,
                                 const std::optional<WallLine>& wall) {
  const FootstepMpc& mpc = *planner.mpc;
  const int N = mpc.def.samples;
  FootstepMpcInput& in = planner.input;
  const int first = fillWalkingMpcInput(planner, nominal, live, timeline, phase, state, wall, in);
  const int m = in.num_steps;
  if (in.frozen_first_step_p_W && planner.frozen_step != first) {
    planner.frozen_step = first;
    planner.frozen_p_W = *in.frozen_first_step_p_W;
  }

  // the state: the measured CoM weighs in only while a step that can still move lands soon
  double f = planner.def.state_feedback;
  if (state.state_feedback >= 0.0 && state.state_feedback <= 1.0) {
    f = state.state_feedback;
  } else if (planner.def.feedback_horizon > 0.0) {
    const int free_step = first + (in.frozen_first_step_p_W ? 1 : 0);
    double t_touchdown = std::numeric_limits<double>::infinity();
    if (m > (in.frozen_first_step_p_W ? 1 : 0)) {
      for (int k = phase.phase_hint; k < static_cast<int>(timeline.phases.size()); ++k) {
        const GaitPhase& p = timeline.phases[static_cast<std::size_t>(k)];
        if (p.step == free_step && p.type != GaitPhaseType::DoubleSupport) {
          t_touchdown = p.t_end;
          break;
        }
      }
    }
    if (t_touchdown - state.t_plan > planner.def.feedback_horizon) f = 0.0;
  }
  for (int a = 0; a < 2; ++a) {
    const ComZmp2& r = state.reference;
    in.x0_W(0, a) = r.p_WCom(a) + f * (state.p_WCom(a) - r.p_WCom(a));
    in.x0_W(1, a) = r.v_WCom(a) + f * (state.v_WCom(a) - r.v_WCom(a));
    in.x0_W(2, a) = r.a_WCom(a);
  }

  solveFootstepMpc(mpc, in, planner.workspace, planner.result);
  if (planner.result.status == FootstepMpcStatus::Infeasible && in.fixed_slack_samples > 0) {
    in.fixed_slack_samples = 0;
    ++planner.slack_free_fallbacks;
    solveFootstepMpc(mpc, in, planner.workspace, planner.result);
  }
  ++planner.solves;
  planner.first_step = first;
  planner.has_probe = false;
  if (state.probe_measured) {
    FootstepMpcInput& pin = planner.probe_input;
    pin = in;  // same sizes: no allocation
    for (int a = 0; a < 2; ++a) {
      pin.x0_W(0, a) = state.p_WCom(a);
      pin.x0_W(1, a) = state.v_WCom(a);
    }
    pin.fixed_slack_samples = std::clamp(state.probe_slack_free_samples, 0, N);
    solveFootstepMpc(mpc, pin, planner.probe_workspace, planner.probe);
    if (planner.probe.status == FootstepMpcStatus::Infeasible && pin.fixed_slack_samples > 0) {
      pin.fixed_slack_samples = 0;
      ++planner.slack_free_fallbacks;
      solveFootstepMpc(mpc, pin, planner.probe_workspace, planner.probe);
    }
    planner.has_probe = true;
  }
  const FootstepMpcResult& r = planner.result;
  if (r.status != FootstepMpcStatus::Optimal) {
    ++planner.failures;
    ++planner.consecutive_failures;
    return r.status;
  }
  planner.consecutive_failures = 0;
  for (int j = 0; j < m; ++j) {
    if (j == 0 && in.frozen_first_step_p_W) continue;
    live.steps[static_cast<std::size_t>(first + j)].target.p_W = r.p_WStep.col(j);
  }
  // same sizes: the copy does not allocate
  planner.plan = r;
  planner.has_plan = true;
  planner.t_plan_solved = state.t;
  return r.status;
}

ComZmp2 walkingMpcReferenceAt(const WalkingMpcPlanner& planner, double t) {
  return footstepMpcPlanAt(*planner.mpc, planner.plan, t - planner.t_plan_solved);
}

Eigen::Vector2d nominalPlanVelocity(const GaitTimeline& timeline, double t_plan, double horizon) {
  const auto mid = [&](double t) {
    const GaitPhase& p = timeline.phases[static_cast<std::size_t>(phaseIndexAt(timeline, t))];
    return Eigen::Vector2d(0.5 * (p.sole_end[0].p_W + p.sole_end[1].p_W));
  };
  return (mid(t_plan + horizon) - mid(t_plan)) / horizon;
}

}  // namespace pushsim::control
