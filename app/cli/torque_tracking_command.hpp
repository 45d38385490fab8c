#pragma once
// `pushsim torque-tracking`: the sine torque-tracking experiment of thesis Fig. 2.2 with
// the old (eq. 2.1) and the new (eq. 2.2) torque loop. It plots the desired against the
// applied torque for both loops. It prints the amplitude ratio, phase lag and RMS error
// measured in simulation next to the values of the loop's analytic transfer function.
// control/actuator/torque_tracking.hpp documents the experiment.
#include <CLI/CLI.hpp>

namespace pushsim::app {

/// Adds `torque-tracking --out PNG [--csv CSV] [--freq HZ] [--amplitude NM] [--noise RAD]
/// [--locked]`. Bad values throw CLI::ParseError or std::invalid_argument from the
/// callback, which `pushsim` maps to exit code 2.
void registerTorqueTrackingCommand(CLI::App& app);

}  // namespace pushsim::app
