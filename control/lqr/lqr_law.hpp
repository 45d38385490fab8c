#pragma once
// The per-tick LQR law (thesis eq. 3.20):
//     x   = [q [-] q_ref; v - v_ref]          (2 nv; difference() of configuration.hpp, so the
//                                             base orientation error is the log map)
//     tau = tau0 - K x                         [N m]
// q_ref, v_ref may move (reference_motion.hpp); K and tau0 stay those of the linearization
// posture. It never allocates once the workspace exists.
#include <Eigen/Core>

#include "control/model/model.hpp"

namespace pushsim::control {

struct LqrLawWorkspace {
  explicit LqrLawWorkspace(const Model& model) : x(Eigen::VectorXd::Zero(2 * model.nv)) {}
  Eigen::VectorXd x;  // the last state error [m, rad, m/s, rad/s]
};

/// Writes tau (size nj) = tau0 - K x. K: nj x 2nv, tau0: nj.
/// @pre sizes as documented (checked with assertions only: this runs every tick).
void lqrLaw(const Model& model, const Eigen::MatrixXd& K, const Eigen::VectorXd& tau0,
            const Eigen::VectorXd& q_ref, const Eigen::VectorXd& v_ref, const Eigen::VectorXd& q,
            const Eigen::VectorXd& v, LqrLawWorkspace& ws, Eigen::VectorXd& tau);

}  // namespace pushsim::control
