#pragma once
// The cart-table model of walking (Kajita 2003; thesis eq. 4.3), one horizontal axis: a CoM at
// the constant height z_c whose ZMP is
//     p = c - (z_c / g) cdd.
// With the CoM jerk u held constant over each period T, the state x = [c, cd, cdd] moves
// exactly as the cubic c(t) = c + cd t + cdd t^2 / 2 + u t^3 / 6, which sampled at t = T gives
// the discrete model (CONTROL_NOTES sec. 3):
//     x_{k+1} = A x_k + B u_k,   A = [[1, T, T^2/2], [0, 1, T], [0, 0, 1]],
//     B = [T^3/6, T^2/2, T]^T,   p_k = C x_k,   C = [1, 0, -z_c/g].
// The x and y axes are decoupled and share A, B, C. The same cubic gives the state at any
// time inside a period, which is how a 1 kHz loop reads a model sampled more coarsely.
#include <Eigen/Core>

namespace pushsim::control {

/// One axis of the discrete cart-table. Build it with makeCartTable; it does not change.
struct CartTable {
  double com_height = 0.0;  // z_c, CoM height above the ZMP plane [m]
  double period = 0.0;      // T [s]
  double gravity = 0.0;     // g [m/s^2]
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();  // state transition over T
  Eigen::Vector3d B = Eigen::Vector3d::Zero();      // jerk input over T
  Eigen::RowVector3d C = Eigen::RowVector3d::Zero();  // ZMP output
};

/// The cart-table for the CoM height z_c [m], period T [s] and gravity g [m/s^2].
/// @throws std::invalid_argument naming the argument unless all three are finite and > 0.
CartTable makeCartTable(double com_height, double period, double gravity = 9.81);

/// x_{k+1} = A x_k + B u for the state x = [c, cd, cdd] [m, m/s, m/s^2] and jerk u [m/s^3].
inline Eigen::Vector3d stepCartTable(const CartTable& model, const Eigen::Vector3d& x,
                                     double jerk) {
  return model.A * x + model.B * jerk;
}

/// The state a time tau [s] after x when the jerk u [m/s^3] is held: the exact cubic, so
/// tau = T gives stepCartTable and tau = 0 gives x.
/// @pre 0 <= tau <= T of the period over which u is held (any tau evaluates the same cubic).
inline Eigen::Vector3d cartTableStateAt(const Eigen::Vector3d& x, double jerk, double tau) {
  const double t2 = tau * tau;
  return {x[0] + x[1] * tau + x[2] * t2 / 2.0 + jerk * t2 * tau / 6.0,
          x[1] + x[2] * tau + jerk * t2 / 2.0,
          x[2] + jerk * tau};
}

/// The ZMP p = c - (z_c / g) cdd of the state x [m].
inline double cartTableZmp(const CartTable& model, const Eigen::Vector3d& x) {
  return model.C * x;
}

}  // namespace pushsim::control
