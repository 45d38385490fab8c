#include "control/walking/walking_phase.hpp"

#include <algorithm>
#include <optional>

namespace pushsim::control {

WalkingPhaseState initialWalkingPhase(const FootstepPlan& plan) {
  WalkingPhaseState s;
  s.stance[0] = plan.start[0];
  s.stance[1] = plan.start[1];
  return s;
}

WalkingPhaseEvents advanceWalkingPhase(const ContactEstimatorDef& def, const FootstepPlan& plan,
                                       const GaitTimeline& timeline, WalkingPhaseState& st,
                                       double t, double dt, const double f_normal[2],
                                       const SolePose2 measured[2]) {
  WalkingPhaseEvents ev;
  const double t_plan = t - st.plan_delay;
  st.phase_hint = phaseIndexFrom(timeline, st.phase_hint, t_plan);
  const GaitPhase& phase = timeline.phases[static_cast<size_t>(st.phase_hint)];

  // the plan's single support of the next step lifts its swing foot off now
  if (!plan.lift_feet) {
    // the weight moves, the feet stay: the plan's steps only pass
    if (phase.type != GaitPhaseType::DoubleSupport && phase.step >= st.next_step) st.next_step = phase.step + 1;
  } else if (st.support == SupportState::Double && phase.type != GaitPhaseType::DoubleSupport &&
             phase.step == st.next_step) {
    const Side swing = *swingSide(phase.type);
    st.support = standingOn(otherSide(swing));
    st.swing_step = phase.step;
    st.t_liftoff = t;
    st.t_touchdown_plan = phase.t_end;
    ev.liftoff = true;
  }

  // the estimator times the swing on the simulation's clock: it does not stop for a late foot
  const GaitPhase* next = nullptr;
  std::optional<Side> next_swing;
  const std::size_t following = static_cast<size_t>(st.phase_hint) + 1;
  if (plan.lift_feet && st.support == SupportState::Double && phase.type == GaitPhaseType::DoubleSupport &&
      following < timeline.phases.size()) {
    next = &timeline.phases[following];
    // only in the second half of the double support: earlier the weight is still shifting
    const bool shifted = t_plan >= phase.t_begin + 0.5 * phase.duration();
    if (next->step == st.next_step && shifted) next_swing = swingSide(next->type);
  }
  std::optional<Side> landed;
  if (plan.lift_feet && st.support == SupportState::Double && phase.type == GaitPhaseType::DoubleSupport &&
      st.next_step > 0 && t_plan < phase.t_begin + 0.5 * phase.duration()) {
    landed = plan.steps[static_cast<size_t>(st.next_step - 1)].side;
  }
  std::array<FootContactInput, 2> input;
  for (const Side side : {Side::Left, Side::Right}) {
    FootContactInput& in = input[static_cast<size_t>(index(side))];
    in.f_normal = f_normal[index(side)];
    in.plan = stancePlan();
    if (st.support != SupportState::Double && side == swingFoot(st.support)) {
      const double T = plan.steps[static_cast<size_t>(st.swing_step)].single_support;
      in.plan = swingPlan(st.t_liftoff, st.t_liftoff + T);
    } else if (next_swing && *next_swing == side) {
      // late in a double support the weight has left the foot that swings next: it may come
      // off the ground a little before its lift-off, which is no unexpected lift-off
      in.plan = swingPlan(next->t_begin + st.plan_delay, next->t_end + st.plan_delay);
    } else if (landed && *landed == side) {
      // early in the double support after a touchdown the weight has not come to the landed
      // foot yet: resting on the ground it may carry less than liftoff_force
      in.plan = unloadedPlan();
    }
  }
  const ContactEstimate est = updateContacts(def, st.contacts, t, input);
  for (int s = 0; s < 2; ++s) {
    ev.contact[s] = est.event[static_cast<size_t>(s)];
    if (ev.contact[s].kind == ContactEventKind::UnexpectedLiftoff) ++st.unexpected_liftoffs;
    if (ev.contact[s].kind == ContactEventKind::MissingTouchdown) ++st.missing_touchdowns;
  }

  if (st.support != SupportState::Double) {
    const Side swing = swingFoot(st.support);
    const ContactEvent& e = est.event[static_cast<size_t>(index(swing))];
    if (e.kind == ContactEventKind::Touchdown) {
      const Footstep& step = plan.steps[static_cast<size_t>(st.swing_step)];
      st.stance[index(swing)] = measured[index(swing)];
      st.last_landing_error = (measured[index(swing)].p_W - step.target.p_W).norm();
      st.max_landing_error = std::max(st.max_landing_error, st.last_landing_error);
      if (e.timing == TouchdownTiming::Early) ++st.early_touchdowns;
      if (e.timing == TouchdownTiming::Late) ++st.late_touchdowns;
      ++st.steps_landed;
      st.support = SupportState::Double;
      st.next_step = st.swing_step + 1;
      st.swing_step = -1;
      ev.touchdown = true;
    } else if (t + dt - st.plan_delay > st.t_touchdown_plan) {
      // the foot is late: the plan holds at its touchdown until the ground is found
      st.plan_delay = t + dt - st.t_touchdown_plan;
    }
  }
  return ev;
}

}  // namespace pushsim::control
