#pragma once
// A posture with the same feet and the centre of mass elsewhere: every listed sole stays at
// its pose in q0 or moves by a given world offset (a foot lifted off the ground), the base
// keeps its orientation, every joint off the legs keeps its angle, and the CoM moves to a
// target. The one-foot phase of push recovery (control/controller/one_foot_recovery.hpp)
// balances about such a posture: the CoM over the stance foot and the other sole lifted, one
// linearization per contact state at a pose of that state (thesis sec. 4.3-4.4,
// CONTROL_NOTES §3).
//
// Gauss-Newton on the stacked residual (the legs are the joints on the paths from the base to
// the soles; the rest are held):
//     r = [ p_WS - p_WS*,  log(R_WS R_WS*^T)     6 per sole, world axes   [m, rad]
//           p_WCom - p_WCom*                      3                       [m]
//           log(R_WB0^T R_WB)                     3, base axes            [rad]
//           q_j - q0_j                            one per held joint      [rad] ]
// with J = d r / d v from frameJacobian (LocalWorldAligned), J_Com, and selector rows; each
// step solves J dv = -r in the least-squares sense and updates q [+] dv.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "control/model/model.hpp"

namespace pushsim::control {

struct WeightShiftResult {
  Eigen::VectorXd q;  // the posture, size nq
  double residual = std::numeric_limits<double>::infinity();  // |r| at q
  int iterations = 0;
  bool converged = false;  // |r| <= tolerance
};

/// @param soles sole frames that keep their pose, each moved by sole_offsets_W[i] [m]
/// @param p_WCom the CoM target [m]
/// @throws std::invalid_argument on wrong sizes, an unknown frame, or a non-finite target.
WeightShiftResult weightShiftPosture(const Model& model, const Eigen::VectorXd& q0,
                                     const std::vector<std::string>& soles,
                                     const std::vector<Eigen::Vector3d>& sole_offsets_W,
                                     const Eigen::Vector3d& p_WCom, double tolerance = 1e-10,
                                     int max_iterations = 30);

}  // namespace pushsim::control
