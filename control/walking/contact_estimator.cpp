#include "control/walking/contact_estimator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

void require(bool ok, const char* field, const char* range, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("ContactEstimatorDef.") + field + " must be " + range +
                                ", got " + std::to_string(value));
  }
}

constexpr double kNoPlannedTime = std::numeric_limits<double>::quiet_NaN();

TouchdownTiming timingOf(const ContactEstimatorDef& def, double offset) {
  if (std::abs(offset) <= def.ontime_tolerance) return TouchdownTiming::OnTime;
  return offset < 0.0 ? TouchdownTiming::Early : TouchdownTiming::Late;
}

// the event of a debounced change of s.in_contact (already flipped), dated s.t_since
ContactEvent classifyChange(const ContactEstimatorDef& def, FootContactState& s,
                            const FootPlan& plan) {
  const bool swing = plan.phase == FootPlanPhase::Swing;
  ContactEvent e;
  e.t = s.t_since;
  if (!s.in_contact) {
    if (swing && s.progress == SwingProgress::Loaded) {
      s.progress = SwingProgress::Airborne;
      e.kind = ContactEventKind::Liftoff;
      e.offset = e.t - plan.t_liftoff;
    } else if (plan.phase == FootPlanPhase::Unloaded) {
      e.kind = ContactEventKind::None;
      e.offset = kNoPlannedTime;
    } else {
      e.kind = ContactEventKind::UnexpectedLiftoff;
      e.offset = kNoPlannedTime;
    }
    return e;
  }
  e.kind = ContactEventKind::Touchdown;
  if (swing && s.progress == SwingProgress::Airborne) {
    s.progress = SwingProgress::Landed;
    e.offset = e.t - plan.t_touchdown;
    e.timing = timingOf(def, e.offset);
  } else {
    e.timing = TouchdownTiming::Unplanned;
    e.offset = kNoPlannedTime;
  }
  return e;
}

}  // namespace

ContactEstimatorDef defaultContactEstimatorDef() { return ContactEstimatorDef{}; }

void validateContactEstimatorDef(const ContactEstimatorDef& def) {
  require(std::isfinite(def.liftoff_force) && def.liftoff_force >= 0.0, "liftoff_force",
          "finite and >= 0 [N]", def.liftoff_force);
  require(std::isfinite(def.touchdown_force) && def.touchdown_force > def.liftoff_force,
          "touchdown_force", "finite and > liftoff_force [N]", def.touchdown_force);
  require(def.debounce_ticks >= 1, "debounce_ticks", ">= 1 [-]", def.debounce_ticks);
  require(std::isfinite(def.min_touchdown_fraction) && def.min_touchdown_fraction >= 0.0 &&
              def.min_touchdown_fraction <= 1.0,
          "min_touchdown_fraction", "in [0, 1] [-]", def.min_touchdown_fraction);
  require(std::isfinite(def.ontime_tolerance) && def.ontime_tolerance >= 0.0, "ontime_tolerance",
          "finite and >= 0 [s]", def.ontime_tolerance);
  require(std::isfinite(def.missing_timeout) && def.missing_timeout > def.ontime_tolerance,
          "missing_timeout", "finite and > ontime_tolerance [s]", def.missing_timeout);
}

const char* toString(ContactEventKind kind) {
  switch (kind) {
    case ContactEventKind::None: return "none";
    case ContactEventKind::Liftoff: return "lift-off";
    case ContactEventKind::Touchdown: return "touchdown";
    case ContactEventKind::MissingTouchdown: return "missing touchdown";
    case ContactEventKind::UnexpectedLiftoff: return "unexpected lift-off";
  }
  return "?";
}

const char* toString(TouchdownTiming timing) {
  switch (timing) {
    case TouchdownTiming::OnTime: return "on time";
    case TouchdownTiming::Early: return "early";
    case TouchdownTiming::Late: return "late";
    case TouchdownTiming::Unplanned: return "unplanned";
  }
  return "?";
}

FootContactStep nextFootContact(const ContactEstimatorDef& def, const FootContactState& state,
                                double t, double f_normal, const FootPlan& plan) {
  FootContactStep out{state, {}};
  FootContactState& s = out.state;
  const bool swing = plan.phase == FootPlanPhase::Swing;
  if (swing) {
    if (!std::isfinite(plan.t_liftoff) || !std::isfinite(plan.t_touchdown) ||
        plan.t_touchdown <= plan.t_liftoff) {
      throw std::invalid_argument("nextFootContact: a swing plan needs finite times with "
                                  "t_touchdown > t_liftoff, got " +
                                  std::to_string(plan.t_liftoff) + " and " +
                                  std::to_string(plan.t_touchdown));
    }
    // a new swing begins: from the ground, or already off it
    if (!s.in_swing || plan.t_liftoff != s.swing_t_liftoff) {
      s.swing_t_liftoff = plan.t_liftoff;
      s.progress = s.in_contact ? SwingProgress::Loaded : SwingProgress::Airborne;
      s.missing_reported = false;
    }
  }
  s.in_swing = swing;
  const bool awaiting_touchdown = swing && s.progress == SwingProgress::Airborne;

  // does this tick push the flag towards changing? (NaN forces push neither way)
  bool beyond = false;
  if (s.in_contact) {
    beyond = f_normal < def.liftoff_force;
  } else {
    beyond = f_normal > def.touchdown_force;
    if (awaiting_touchdown) {
      // the scuff of lift-off, early in the swing, is not a landing
      const double fraction = (t - plan.t_liftoff) / (plan.t_touchdown - plan.t_liftoff);
      beyond = beyond && fraction >= def.min_touchdown_fraction;
    }
  }
  if (!beyond) {
    s.run_ticks = 0;
  } else {
    if (s.run_ticks == 0) s.t_run = t;
    ++s.run_ticks;
  }

  if (s.run_ticks >= def.debounce_ticks) {
    s.in_contact = !s.in_contact;
    s.t_since = s.t_run;
    s.run_ticks = 0;
    out.event = classifyChange(def, s, plan);
    return out;
  }

  // a lifted foot that is still off well after its planned touchdown: reported once
  if (awaiting_touchdown && !s.missing_reported &&
      t >= plan.t_touchdown + def.missing_timeout) {
    s.missing_reported = true;
    out.event.kind = ContactEventKind::MissingTouchdown;
    out.event.t = t;
    out.event.offset = t - plan.t_touchdown;
  }
  return out;
}

ContactEstimate updateContacts(const ContactEstimatorDef& def, ContactEstimatorState& state,
                               double t, const std::array<FootContactInput, 2>& input) {
  ContactEstimate estimate;
  for (int i = 0; i < 2; ++i) {
    const FootContactStep step =
        nextFootContact(def, state.foot[i], t, input[i].f_normal, input[i].plan);
    state.foot[i] = step.state;
    estimate.in_contact[i] = step.state.in_contact;
    estimate.event[i] = step.event;
  }
  return estimate;
}

}  // namespace pushsim::control
