#pragma once
// The ZMP of the LIPM with a hand force (thesis eqs. 5.3-5.12). Derivation (from the
// Newton-Euler equations 5.1-5.2 with Ldot = 0, cdd_z = 0 and the feet on z = 0; x and y
// are decoupled):
//   Z_hand = (m g c - m c_z cdd + p_z f_xy - p_xy f_z) / (m g - f_z)        (5.3)
//   Z_LIPM = c - c_z cdd / g =: a                                           (5.4)
//   dZ     = Z_hand - Z_LIPM = (p_z f_xy + (a - p_xy) f_z) / (m g - f_z)    (5.9)
// Solving 5.9 for f_xy gives a line in force space parametrized by f_z:
//   f_xy(f_z) = ((p_xy - a - dZ) f_z + m g dZ) / p_z                         (5.12)
#include <Eigen/Core>

#include "control/hand/hand_types.hpp"

namespace pushsim::control {

/// Z_LIPM of eq. 5.4 [m].
Eigen::Vector2d zmpLipm(const HandDef& def, const ComState& com);

/// The ZMP shift dZ produced by a hand force f_W at p_WC (eq. 5.9) [m].
/// @pre f_W.z() < mass g
Eigen::Vector2d zmpShift(const HandDef& def, const ComState& com, const Eigen::Vector3d& p_WC,
                         const Eigen::Vector3d& f_W);

/// The line of eq. 5.12: every force f_W = u_W + v_W f_z shifts the ZMP by dZ.
struct ForceLine {
  Eigen::Vector3d u_W;  // force at f_z = 0 [N]: (m g dZ / p_z, 0)
  Eigen::Vector3d v_W;  // direction per newton of f_z [-]: ((p_xy - a - dZ) / p_z, 1)
};

/// @pre p_WC.z() > 0
ForceLine forceLine(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                    const Eigen::Vector3d& p_WC);

}  // namespace pushsim::control
