#pragma once
// Contact wrench guard: joint torques that the supporting feet can actually transmit.
//
// The LQR is designed for feet welded to the ground (thesis eqs. 3.3-3.4). A welded foot can
// pull and can take any moment; a real sole only pushes, with its centre of pressure (CoP)
// inside the sole. A sideways push asks the double-support LQR for a roll moment that the
// two feet give as a push on one and a pull on the other, so the far foot lifts, the
// welded-foot gains act on a robot they were not designed for, and within tens of
// milliseconds they diverge (docs/lqr.md).
//
// With the contact-consistent dynamics at the measured state (q, v), the contact wrenches are
// affine in the joint torques (CONTROL_NOTES §2):
//     fc(tau) = (Jc M^-1 Jc^T)^-1 (-Jcdot v - Jc M^-1 (S^T tau - h)),
//     F = d fc / d tau = -(Jc M^-1 Jc^T)^-1 Jc M^-1 S^T.
// For each supporting sole (force f and moment n at the sole origin, world axes; rows in the
// sole's axes s_x, s_y, s_z at the posture) the guard requires
//     s_z . f >= min_force                              (the foot keeps pushing)
//     x_lo (s_z . f) <= -s_y . n <= x_hi (s_z . f)      (CoP x = -n_y / f_z inside the sole)
//     y_lo (s_z . f) <=  s_x . n <= y_hi (s_z . f)      (CoP y =  n_x / f_z)
//     |s_x . f| <= mu (s_z . f),  |s_y . f| <= mu (s_z . f)   (the sole does not slide)
//     |s_z . n| <= rho (s_z . f)                        (nor twist about its normal)
// with the sole rectangle shrunk by `margin`: 11 linear rows C (fc(tau_cmd) + F dtau) >= d per
// foot. The friction and torsion rows matter sideways: the push leaves the far foot with about
// min_force, its CoP in a corner of the sole, and the welded-foot law still asks it for a
// lateral force and a yaw moment; without the rows that foot slides and twists under the robot
// and the support polygon shrinks (docs/lqr.md). The guard applies the smallest change, in
// the variable y = E^-1 dtau (E = diag(effort limits), the scaling of R), by one of two metrics:
//   - acceleration (default): the change of the joint accelerations it causes, weighted by
//     the inertia (Gauss' least constraint), plus a small share of the effort metric,
//         min |dqdd|_M^2 / s + eps |y|^2,   dqdd = Phi_c S^T dtau,
//         Phi_c = M^-1 - M^-1 Jc^T (Jc M^-1 Jc^T)^-1 Jc M^-1   (the constrained inverse inertia),
//     i.e. H = E S Phi_c S^T E / s + eps I with s = trace(E S Phi_c S^T E) / nj. Torque changes
//     that only move force between the feet cost only eps, so the guard prefers them; with the
//     effort metric it straightened the knees (0.38 rad to the limit in 0.14 s) when a push from
//     the front put the CoP on the heels (docs/lqr.md);
//   - effort: min |y|^2.
// Solved as a dense QP (control/qp, Goldfarb-Idnani, warm-started from the last tick's active
// set). When the commanded torques already satisfy every row it changes nothing; when no
// torque can (the model's robot is beyond its support) it reports Infeasible and leaves the
// torques alone, and the caller falls back to clamping the ankles (cop_guard.hpp).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/controller/cop_guard.hpp"
#include "control/model/contact.hpp"
#include "control/model/data.hpp"
#include "control/model/model.hpp"
#include "control/qp/qp_problem.hpp"
#include "control/qp/qp_solver.hpp"

namespace pushsim::control {

/// What each sole is asked to keep, by the model.
struct WrenchGuardLimits {
  double min_force = 0.0;  // normal force each sole keeps at least [N]
  double margin = 0.0;     // the soles shrunk by this on every side [m]
  double friction = 1.0;   // Coulomb coefficient mu of the friction pyramid's rows [-]
  double torsion = 1.0;    // rho of |n_z| <= rho f_z, the yaw moment a sole may take [m]
};

struct ContactWrenchGuard {
  bool enabled = false;
  WrenchGuardLimits limits;
  // eps of the acceleration metric (see above); 0: the effort metric alone
  double acceleration_metric_regularization = 0.0;
  ContactSet feet;               // the supporting soles, flat contacts, in `soles` order
  std::vector<FootGuard> soles;  // their rectangles and poses at the posture
  Eigen::VectorXd effort;        // joint effort limits E [N m], nj
  Eigen::MatrixXd C;             // 11 rows per sole on the stacked contact wrench (constant)
  Eigen::VectorXd d;             // their right-hand sides [N]
};

enum class WrenchGuardOutcome {
  Off,         // disabled
  Satisfied,   // the commanded torques already meet every row: unchanged
  Corrected,   // changed by the smallest torque that meets them
  Infeasible,  // no torque meets them (or the QP failed): unchanged
  ModelError,  // the contact matrix was singular: unchanged
};

const char* toString(WrenchGuardOutcome outcome);

/// Scratch and warm start of the guard, built once per (model, guard).
struct ContactWrenchGuardData {
  ContactWrenchGuardData(const Model& model, const ContactWrenchGuard& guard);
  Data data;
  ContactData cdata;
  Eigen::MatrixXd identity;     // m x m
  Eigen::MatrixXd G_inv;        // m x m, (Jc M^-1 Jc^T)^-1
  Eigen::MatrixXd U;            // nv x m, M^-1 Jc^T (Jc M^-1 Jc^T)^-1
  Eigen::MatrixXd F;            // m x nj, d fc / d tau
  Eigen::MatrixXd CF;           // rows x nj
  Eigen::MatrixXd Minv_S;       // nv x nj, M^-1 S^T (acceleration metric)
  Eigen::MatrixXd GF;           // m x nj, G F
  Eigen::MatrixXd H;            // nj x nj, E S Phi_c S^T E
  QpProblem qp;                 // in the scaled variable y = E^-1 dtau
  QpWorkspace workspace;
  QpResult result;
  Eigen::VectorXi warm;         // active set of the last solve
  int n_warm = 0;
};

/// The guard of the soles `soles` at posture q: their rectangles from the feet's collision
/// boxes (as makeFootGuard) and the constraint rows. It is built disabled, whatever
/// `enabled`, when the soles' contact Jacobian at q is rank deficient (relative QR pivot
/// 1e-10): the foot wrenches are then not determined by the torques.
/// @throws std::invalid_argument as makeFootGuard(), for an unknown frame, a margin that
///   leaves no sole, a friction coefficient that is not > 0, a torsion radius < 0, or a joint
///   without an effort limit.
ContactWrenchGuard makeContactWrenchGuard(const Model& model, const Eigen::VectorXd& q,
                                          const std::vector<std::string>& soles, bool enabled,
                                          const WrenchGuardLimits& limits);

/// Corrects tau (size nj) in place for the state (q, v). No allocation.
WrenchGuardOutcome applyContactWrenchGuard(const Model& model, const ContactWrenchGuard& guard,
                                           ContactWrenchGuardData& gd, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& v, Eigen::VectorXd& tau);

}  // namespace pushsim::control
