#include "control/controller/support_switch.hpp"

#include <algorithm>
#include <cmath>

namespace pushsim::control {
namespace {

SupportSwitchState enter(SupportPhase phase, Stance stance, double t) { return {phase, stance, t}; }

// the DCM measured towards the stance side (positive: over or past the stance foot)
double towardsStance(Stance stance, double dcm_lateral) {
  return stance == Stance::Left ? dcm_lateral : -dcm_lateral;
}

}  // namespace

const char* toString(SupportPhase phase) {
  switch (phase) {
    case SupportPhase::Double: return "double support";
    case SupportPhase::OneFoot: return "one foot";
    case SupportPhase::Lowering: return "lowering the foot";
    case SupportPhase::Recentering: return "shifting back";
  }
  return "?";
}

SupportSwitchState nextSupportPhase(const SupportSwitchDef& def, const SupportSwitchState& state,
                                    double t, double dcm_lateral, double left_force,
                                    double right_force) {
  const double elapsed = t - state.t_phase;
  const Stance out_side = dcm_lateral > 0.0 ? Stance::Left : Stance::Right;
  switch (state.phase) {
    case SupportPhase::Double:
      if (std::abs(dcm_lateral) > def.lift_dcm) return enter(SupportPhase::OneFoot, out_side, t);
      return state;
    case SupportPhase::OneFoot: {
      const int s = static_cast<int>(state.stance);
      const double lean = towardsStance(state.stance, def.lean[s]);
      const double dcm = towardsStance(state.stance, dcm_lateral);
      if (elapsed >= def.min_hold_time && std::abs(dcm - lean) <= def.hold_tolerance) {
        return enter(SupportPhase::Lowering, state.stance, t);
      }
      return state;
    }
    case SupportPhase::Lowering: {
      const double far_force = state.stance == Stance::Left ? right_force : left_force;
      if (far_force >= def.touchdown_force || elapsed >= def.lower_time + def.touchdown_timeout) {
        return enter(SupportPhase::Recentering, state.stance, t);
      }
      return state;
    }
    case SupportPhase::Recentering: {
      const int s = static_cast<int>(state.stance);
      const double rearm = std::max(def.lift_dcm, std::abs(def.lean[s]) + def.rearm_margin);
      if (std::abs(dcm_lateral) > rearm) return enter(SupportPhase::OneFoot, out_side, t);
      if (elapsed >= def.recenter_time) return enter(SupportPhase::Double, state.stance, t);
      return state;
    }
  }
  return state;
}

}  // namespace pushsim::control
