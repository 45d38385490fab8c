#include "control/wbc/joint_stop_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace pushsim::control {
namespace {

// the larger root of dt^2 x^2 + (2 v dt + a dt^2) x + v^2 - 2 a e = 0, e = gap - dt v: the
// viability condition of the header with gap = q_max - q, written out in x = qdd
double upperBound(double gap, double v, double a, double dt) {
  const double e = gap - dt * v;
  const double disc = a * a * dt * dt + 4.0 * a * v * dt + 8.0 * a * e;
  if (!(disc >= 0.0)) return -a;  // no qdd keeps it viable: brake as hard as assumed
  return std::max((std::sqrt(disc) - 2.0 * v - a * dt) / (2.0 * dt), -a);
}

}  // namespace

JointAccelerationBounds jointStopBounds(double q, double v, double q_min, double q_max, double a_brake,
                                        double dt) {
  JointAccelerationBounds b;
  if (std::isfinite(q_max)) b.upper = upperBound(q_max - q, v, a_brake, dt);
  if (std::isfinite(q_min)) b.lower = -upperBound(q - q_min, -v, a_brake, dt);
  if (b.lower > b.upper) {
    // both stops at once (a range narrower than the braking allows): the middle of the two
    b.lower = b.upper = 0.5 * (b.lower + b.upper);
  }
  return b;
}

}  // namespace pushsim::control
