#pragma once
// Foot load guard: joint torques that never pull on a supporting foot.
//
// The double-support LQR is designed for both feet welded to the ground (thesis eqs. 3.3-3.4).
// A sideways push asks it for a roll moment that the two feet can only give as a push on one
// and a pull on the other; a real sole cannot pull, so the far foot lifts, the welded-foot
// gains act on a robot they were not designed for, and within tens of milliseconds they
// diverge (docs/lqr.md). The CoP guard (cop_guard.hpp) keeps each foot from rolling about its
// edges; this guard keeps each foot from being lifted. With the contact-consistent dynamics at
// the measured state, the contact wrenches are affine in the torques (CONTROL_NOTES §2):
//     fc = (Jc M^-1 Jc^T)^-1 (-Jcdot v - Jc M^-1 (S^T tau - h))
// so the normal force of foot i is f_i(tau) = f_i(tau_cmd) + a_i^T (tau - tau_cmd) with
//     a_i = -S M^-1 Jc^T (Jc M^-1 Jc^T)^-1 e_i.
// When a foot's predicted normal force falls below `min_force`, the guard applies the smallest
// torque change in the metric W = diag(1 / effort^2) (the effort scaling of R) that lifts the
// violated forces to `min_force`:
//     min (dtau^T W dtau)  s.t.  a_i^T dtau = min_force - f_i(tau_cmd)   for the violated i
//     dtau = W^-1 A^T (A W^-1 A^T)^-1 (f_min - f_A)
// The robot may still tip onto one foot (gravity and the push do that); the torques just stop
// helping it to.
#include <Eigen/Core>
#include <string>

#include "control/model/contact.hpp"
#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

struct FootLoadGuard {
  bool enabled = false;
  double min_force = 0.0;     // normal force each foot is kept at, at least [N]
  ContactSet feet;            // the two soles, flat, left first
  Eigen::VectorXd effort_sq;  // W^-1 = effort limits squared [N^2 m^2], nj
};

/// Scratch of the guard, built once per (model, guard).
struct FootLoadGuardData {
  FootLoadGuardData(const Model& model, const FootLoadGuard& guard);
  Data data;
  ContactData cdata;
  Eigen::VectorXd e, w, u;        // m, m, nv
  Eigen::VectorXd a[2];           // nj, the normal-force gradients
  Eigen::VectorXd normal_force;   // 2, predicted for the commanded torques [N]
};

/// The guard of the two soles `left_sole`, `right_sole`.
/// @throws std::invalid_argument naming a frame the model lacks, or a joint without an
///   effort limit.
FootLoadGuard makeFootLoadGuard(const Model& model, const std::string& left_sole,
                                const std::string& right_sole, bool enabled, double min_force);

/// Corrects tau (size nj) in place for the state (q, v); returns how many feet were guarded
/// (0, 1 or 2). No allocation. A failed contact solve (singular contact matrix) leaves tau
/// unchanged and returns 0.
int applyFootLoadGuard(const Model& model, const FootLoadGuard& guard, FootLoadGuardData& gd,
                       const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& tau);

}  // namespace pushsim::control
