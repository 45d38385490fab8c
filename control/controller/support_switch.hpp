#pragma once
// Contact switching for push recovery in double support. When a sideways push carries the
// capture point further out than both feet can hold, the robot lifts the far foot, balances on
// the loaded one with one-foot gains, puts the far foot back down and shifts back over both
// feet (a small gain library with one linearization per contact state, thesis sec. 4.3-4.4,
// CONTROL_NOTES §3). This file is the phase logic as data and one plain function;
// one_foot_recovery.hpp has the laws, postures and references, lqr_controller.hpp runs them.
//
//   Double      -> OneFoot      the lateral DCM is more than lift_dcm out; the stance foot is
//                               the one on that side
//   OneFoot     -> Lowering     after min_hold_time, once the DCM is within hold_tolerance of
//                               the one-foot posture's CoM (the push is caught)
//   Lowering    -> Recentering  the far foot's sensor reads touchdown_force, or lower_time +
//                               touchdown_timeout have passed
//   Recentering -> Double       after recenter_time
//   Recentering -> OneFoot      the DCM is out again, past max(lift_dcm, |lean| + rearm_margin)
// As in the thesis' walking experiments, a foot counts as down only once its force sensor feels
// it, not when the plan says so.
//
// DCM (LIPM capture point): xi = c + cdot / omega, omega = sqrt(g / z_c); "lateral" is its
// component along the unit axis from the right sole to the left, from the soles' midpoint [m].
#include <string_view>

namespace pushsim::control {

enum class SupportPhase { Double = 0, OneFoot = 1, Lowering = 2, Recentering = 3 };

const char* toString(SupportPhase phase);

/// True where the one-foot law runs.
inline bool onOneFoot(SupportPhase phase) {
  return phase == SupportPhase::OneFoot || phase == SupportPhase::Lowering;
}

enum class Stance { Left = 0, Right = 1 };

struct SupportSwitchDef {
  double lift_dcm = 0.09;              // [m]
  double lean[2] = {0.07, -0.07};      // lateral CoM of the one-foot posture, left and right stance [m]
  double rearm_margin = 0.03;          // [m]
  double hold_tolerance = 0.02;        // [m]
  double min_hold_time = 0.2;          // [s]
  double lower_time = 0.3;             // [s]
  double touchdown_force = 50.0;       // [N]
  double touchdown_timeout = 0.3;      // [s]
  double recenter_time = 1.0;          // [s]
};

struct SupportSwitchState {
  SupportPhase phase = SupportPhase::Double;
  Stance stance = Stance::Left;  // the supporting foot outside Double
  double t_phase = 0.0;          // when the phase began [s]
};

/// The phase after one control tick at time t [s], with the lateral DCM [m] and the measured
/// normal forces of the left and right soles [N].
SupportSwitchState nextSupportPhase(const SupportSwitchDef& def, const SupportSwitchState& state,
                                    double t, double dcm_lateral, double left_force,
                                    double right_force);

}  // namespace pushsim::control
