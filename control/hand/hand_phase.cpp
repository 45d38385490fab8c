#include "control/hand/hand_phase.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {

const char* toString(HandPhase phase) {
  switch (phase) {
    case HandPhase::Idle: return "idle";
    case HandPhase::Reaching: return "reaching";
    case HandPhase::Contact: return "contact";
    case HandPhase::Releasing: return "releasing";
  }
  return "?";
}

void validateHandPhaseDef(const HandPhaseDef& def) {
  auto check = [](double x, bool strictly, const char* name) {
    if (!std::isfinite(x) || (strictly ? !(x > 0.0) : !(x >= 0.0))) {
      throw std::invalid_argument(std::string("HandPhaseDef.") + name + " must be finite and " +
                                  (strictly ? "> 0" : ">= 0"));
    }
  };
  check(def.slack_threshold, true, "slack_threshold");
  check(def.reach_speed, true, "reach_speed");
  check(def.reach_time_min, false, "reach_time_min");
  check(def.reach_timeout, false, "reach_timeout");
  check(def.contact_force, true, "contact_force");
  check(def.release_after, false, "release_after");
  check(def.return_time, false, "return_time");
  check(def.contact_lost_after, false, "contact_lost_after");
}

double handReachTime(const HandPhaseDef& def, double distance) {
  return std::max(def.reach_time_min, distance / def.reach_speed);
}

int handSlackFreeSamples(const HandPhaseDef& def, const HandPhaseState& state, double distance, double period,
                         int samples) {
  if (state.phase == HandPhase::Contact) return 0;
  const double t_reach = handReachTime(def, distance);
  return std::clamp(static_cast<int>(std::ceil(t_reach / period - 1e-9)), 0, samples);
}

namespace {

void enter(HandPhaseState& s, HandPhase phase, double t) {
  s.phase = phase;
  s.t_enter = t;
}

}  // namespace

HandPhaseEvents stepHandPhase(const HandPhaseDef& def, HandPhaseState& s, const HandPhaseInput& in) {
  HandPhaseEvents ev;
  const bool needs_hand = in.max_slack > def.slack_threshold || in.tipping;
  switch (s.phase) {
    case HandPhase::Idle: {
      if (!needs_hand) break;
      int pick = -1;
      if (in.preferred >= 0 && in.candidates[static_cast<std::size_t>(in.preferred)].arm >= 0) {
        pick = in.preferred;
      } else {
        for (std::size_t i = 0; i < in.candidates.size(); ++i) {
          const HandCandidate& c = in.candidates[i];
          if (c.arm < 0) continue;
          if (pick < 0 || c.distance < in.candidates[static_cast<std::size_t>(pick)].distance) {
            pick = static_cast<int>(i);
          }
        }
      }
      if (pick < 0) break;  // nothing within reach: the steps and the ankles are all there is
      const HandCandidate& c = in.candidates[static_cast<std::size_t>(pick)];
      s.contact = pick;
      s.arm = c.arm;
      s.t_reach = handReachTime(def, c.distance);
      s.t_calm = -1.0;
      enter(s, HandPhase::Reaching, in.t);
      ev.reach = true;
      break;
    }
    case HandPhase::Reaching:
      if (needs_hand) {
        s.t_calm = -1.0;
      } else if (s.t_calm < 0.0) {
        s.t_calm = in.t;
      }
      if (in.hand_force >= def.contact_force) {
        enter(s, HandPhase::Contact, in.t);
        s.t_calm = needs_hand ? -1.0 : in.t;
        s.t_lost = -1.0;
        ev.contact = true;
      } else if (in.t - s.t_enter > s.t_reach + def.reach_timeout ||
                 (s.t_calm >= 0.0 && in.t - s.t_calm >= def.release_after)) {
        // no wall where it was expected, or the steps caught the push on the way
        enter(s, HandPhase::Releasing, in.t);
        ev.gave_up = true;
      }
      break;
    case HandPhase::Contact:
      if (in.hand_force >= def.contact_force) {
        s.t_lost = -1.0;
      } else if (s.t_lost < 0.0) {
        s.t_lost = in.t;
      }
      if (needs_hand) {
        s.t_calm = -1.0;
      } else if (s.t_calm < 0.0) {
        s.t_calm = in.t;
      }
      if (s.t_lost >= 0.0 && in.t - s.t_lost >= def.contact_lost_after - 1e-9) {  // periods of 0.1 s add up inexactly
        // off the wall (the body moved away, or the palm slid off): a force asked of a wall
        // that is not there would only push the arm out
        enter(s, HandPhase::Releasing, in.t);
        ev.release = true;
        ev.lost = true;
      } else if (!in.held_in_reach) {
        // walking on with the palm fixed to the wall drags the arm behind the body, and the
        // hand task pulls the trunk back towards the point (docs/hand.md sec. 13)
        enter(s, HandPhase::Releasing, in.t);
        ev.release = true;
        ev.out_of_reach = true;
      } else if (s.t_calm >= 0.0 && in.t - s.t_calm >= def.release_after) {
        enter(s, HandPhase::Releasing, in.t);
        ev.release = true;
      }
      break;
    case HandPhase::Releasing:
      if (in.t - s.t_enter >= def.return_time) {
        enter(s, HandPhase::Idle, in.t);
        s.contact = -1;
        s.arm = -1;
        ev.idle = true;
      }
      break;
  }
  return ev;
}

}  // namespace pushsim::control
