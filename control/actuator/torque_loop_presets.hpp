#pragma once
// The two torque-loop settings of thesis sec. 2.2, and the ideal torque source.
//
// The thesis gives the structure of each loop, not its numbers, so the gains are a design
// rule. Each loop is a PI whose zero cancels the actuator pole (ki = kp / T_a). The loop
// gain is then about w_c e^{-s tau} / s, with crossover w_c = kp / T_a and latency tau. The
// latency is the transport delay plus half an inner step of hold. w_c is set as high as
// that latency allows with a comfortable phase margin, pi/2 - w_c tau.
// - eq. 2.1, old loop: the PID runs offboard at 1 kHz. The load-cell force and the valve
//   command each cross the link to the GDC cards, so 2 ms of delay, and tau = 2.5 ms.
//   w_c = 240 rad/s gives a 56 degree margin. The velocity compensation k_vc = k_p cancels
//   the piston flow, and b = -beta cancels the valve offset.
// - eq. 2.2, new loop: the PID runs on the GDC card at 5 kHz with one sample of delay, so
//   tau = 0.3 ms. w_c = 800 rad/s gives a 76 degree margin. There is no velocity
//   compensation, and b = -beta.
// The thesis lowered the torque gains of the new loop. With our normalised units the gain
// that the latency allows is the meaningful one, and the 5 kHz loop allows more. That is
// what lets it do without k_vc. Both loops use the same HydraulicPlant: it is the same
// robot.
#include <Eigen/Core>

#include "control/actuator/torque_loop.hpp"

namespace pushsim::control {

/// Crossover of the old, 1 kHz offboard loop [rad/s].
inline constexpr double kEq21Crossover = 240.0;
/// Crossover of the new, 5 kHz onboard loop [rad/s].
inline constexpr double kEq22Crossover = 800.0;

/// The design rule of both loops: a PI whose zero cancels the actuator pole, with crossover
/// `crossover` [rad/s]: kp = crossover T_a, ki = crossover, b = -beta, no derivative.
/// @throws std::invalid_argument if plant.time_constant <= 0.
TorqueLoopGains crossoverGains(double crossover, const HydraulicPlant& plant);

/// Old loop, eq. 2.1: tau = PID(F, F_des) + k_vc qdot + b at 1 kHz, 2 steps of delay.
/// @throws std::invalid_argument if the def is invalid (e.g. effort_limit <= 0).
TorqueLoopDef eq21TorqueLoopDef(const Eigen::VectorXd& effort_limit,
                                const HydraulicPlant& plant = {});

/// New loop, eq. 2.2: tau = PID(F, F_des) + b at 5 kHz, 1 step of delay.
/// @throws std::invalid_argument if the def is invalid.
TorqueLoopDef eq22TorqueLoopDef(const Eigen::VectorXd& effort_limit,
                                const HydraulicPlant& plant = {});

/// Ideal torque source: applied = clamp(desired, -effort_limit, effort_limit).
/// @throws std::invalid_argument if the def is invalid.
TorqueLoopDef idealTorqueSourceDef(const Eigen::VectorXd& effort_limit);

}  // namespace pushsim::control
