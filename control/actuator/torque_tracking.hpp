#pragma once
// The sine torque-tracking experiment of thesis Fig. 2.2, run on one joint. A sine of
// desired torque, sampled at the control rate, goes through the torque loop. The loop's
// joint drives a JointLoad. Sensing, the loop and the load are stepped as in the simulator:
// sense -> torque loop -> physics, once per control tick.
//
// The output records both series. It gives the amplitude ratio and phase lag measured
// from them by a sine fit over whole periods after a settling time, and the same two
// quantities from the analytic response of torque_loop_response.hpp.
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"
#include "control/actuator/torque_loop_response.hpp"

namespace pushsim::control {

struct TorqueTrackingDef {
  double frequency = 5.0;    // desired torque sine frequency [Hz]
  double amplitude = 20.0;   // its amplitude [N m]
  double offset = 0.0;       // its mean [N m]
  double settle_time = 3.0;  // time before the measurement window [s]
  int periods = 10;          // measurement window [periods of the sine]
  JointLoad load;            // what the joint drives
  JointSensingDef sensing;   // its rate is the control rate
};

/// @throws std::invalid_argument naming the field (e.g. "TorqueTrackingDef.frequency").
void validateTorqueTrackingDef(const TorqueTrackingDef& def);

struct TorqueTrackingResult {
  std::vector<double> time;     // start of each control tick [s]
  std::vector<double> desired;  // desired torque during the tick [N m]
  std::vector<double> applied;  // applied torque, averaged over the tick [N m]
  std::size_t window_begin = 0; // first sample of the measurement window
  double amplitude_ratio = 0.0;      // measured |applied| / |desired| [-]
  double phase_lag_deg = 0.0;        // measured lag of applied behind desired [deg]
  double rms_error = 0.0;            // RMS of applied - desired over the window [N m]
  std::complex<double> analytic;     // H(e^{j w T}) of the lifted loop model
  double analytic_ratio = 0.0;       // |H| [-]
  double analytic_phase_lag_deg = 0.0;  // -arg H [deg]
  double analytic_rms_error = 0.0;   // noise-free steady state: amplitude |1 - H| / sqrt 2 [N m]
  std::int64_t nonfinite_inputs = 0; // counted warnings of the loop
};

/// Runs the experiment with the single-joint loop `loop`.
/// @throws std::invalid_argument if a def is invalid, `loop` does not have exactly one
/// joint, or the sine frequency is not below the control Nyquist frequency.
TorqueTrackingResult runTorqueTracking(const TorqueTrackingDef& def, const TorqueLoopDef& loop);

}  // namespace pushsim::control
