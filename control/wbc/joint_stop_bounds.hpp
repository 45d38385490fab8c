#pragma once
// Acceleration bounds that keep a joint off its stops (docs/id_qp.md, "Joint stops").
//
// A torque controller that commands accelerations one control step at a time can run a joint
// into its URDF limit at speed: the bound qdd <= 2 (q_max - q - dt v) / dt^2 of one step ahead
// keeps q inside, but only by asking, in the last step, for a deceleration no motor has. The
// bound here is that of viability (Del Prete 2018, "Joint position and velocity bounds in
// discrete-time acceleration/torque control of robot manipulators", IEEE RA-L): after one step
// of dt at qdd, the joint must still be able to stop before q_max by decelerating at a_brake,
//     v1^2 <= 2 a_brake (q_max - q1),   v1 = v + dt qdd,   q1 = q + dt v + dt^2 qdd / 2,
// whose larger root in qdd is the upper bound (the lower bound mirrors it at q_min). A state
// that is no longer viable (too fast, or past the stop: Bullet's stops are soft) is bounded by
// -a_brake, the hardest braking the bound assumes, so that the bounds never ask for more.
#include <limits>

namespace pushsim::control {

struct JointAccelerationBounds {
  double lower = -std::numeric_limits<double>::infinity();  // [rad/s^2]
  double upper = std::numeric_limits<double>::infinity();   // [rad/s^2]
};

/// The bounds on qdd for a joint at q [rad] moving at v [rad/s], with stops q_min <= q_max
/// [rad] (an infinite one: no bound on that side), braking at a_brake > 0 [rad/s^2] within
/// steps of dt > 0 [s]. Always lower <= upper, lower <= a_brake and upper >= -a_brake.
JointAccelerationBounds jointStopBounds(double q, double v, double q_min, double q_max, double a_brake,
                                        double dt);

}  // namespace pushsim::control
