#pragma once
// Linearization of the contact-consistent dynamics about a posture held at rest (thesis
// sec. 3.3), and its reduction to the constraint-consistent subspace.
//
// The dynamics qdd = f(q, v, tau) of control/model/contact.hpp (eqs. 3.5-3.7) are linearized
// about (q0, v = 0, tau0), tau0 the torque that holds q0 (gravity_compensation.hpp):
//     d qdd = Gamma dq + Lambda dv + Phi(q0) S^T dtau                                (3.8)
// - Gamma by central finite differences (3.16) of contactDynamics() over the tangent space:
//   column i is (f(q0 [+] h e_i) - f(q0 [+] -h e_i)) / 2h. The box-plus q [+] dq is
//   integrate(q, dq, 1) of configuration.hpp, so the base orientation is perturbed on SO(3)
//   (3.17-3.18). Ours multiplies on the right, quat * exp(w), because v holds the base
//   velocity in base axes; the thesis' exp(w) * quat is the same in world axes.
// - Lambda = 0: both velocity terms of f are quadratic in v, so their derivative at v = 0
//   vanishes (3.11-3.13).
// - Phi S^T in closed form from M and Jc at q0 (3.6); the dynamics are affine in tau.
// State x = [dq; dv] (2 nv), dq = q [-] q0 (difference()), input u = dtau (nj):
//     A = [0, I; Gamma, 0],   B = [0; Phi S^T]                                     (3.14-3.15)
// Finite differences do not respect the contacts, so A has spurious modes that move the
// feet (cond(A) ~ 1e20 in the thesis). The consistent states satisfy
//     [Jc 0; Jcdot Jc] x = 0,     with Jcdot = 0 at v = 0 (Jcdot is linear in v),
// so N = blkdiag(N_c, N_c), N_c an orthonormal basis of null(Jc) (nv x (nv - m)), and
//     A_m = N^T A N,  B_m = N^T B    (2 (nv - m) states)
// is the minimal realization the LQR is designed on (thesis sec. 3.3, after eq. 3.18).
//
// A rank-deficient Jc (rank r < m at q0, by a column-pivoted QR with relative threshold
// rank_tolerance) has contact forces that no motion and no torque determine: two flat feet
// on legs without ankle roll can squeeze each other along the line through the hips at no
// cost, so Jc M^-1 Jc^T is singular and eq. 3.7 has no unique fc. The motion is unique all
// the same (Jc^T fc does not see the left null space of Jc), and eq. 3.7's null space exists
// whatever the rank. So the constraints are then enforced along P, an orthonormal basis of
// range(Jc(q0)) (m x r): P^T Jc qdd = -P^T Jcdot v, the same P at q0 and at every finite-
// difference sample. At q0 this gives the minimum-norm least-squares forces pinv(G) rhs
// (G = P (P^T G P) P^T), and near q0 the squeeze stays zero, so the samples are smooth in q
// (with the full Jc the squeeze jumps to O(1/h) at a sample that breaks the degeneracy).
// N_c has nv - r columns. With r = m nothing changes (the full Jc as above).
#include <Eigen/Core>
#include <string>

#include "control/model/contact.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

struct ContactLinearizationDef {
  double fd_step = 1e-5;  // central-difference step h on the tangent space [m or rad]; > 0
  double rank_tolerance = 1e-10;  // |pivot| of the column-pivoted QR of Jc, relative to the
                                  // largest, below which Jc counts as rank deficient
};

struct ContactLinearization {
  bool ok = false;
  std::string message;     // why not ok
  int nv = 0;
  int nj = 0;
  int m = 0;               // contact rows
  int rank = 0;            // rank of Jc (m unless contacts are redundant)
  Eigen::MatrixXd Gamma;   // nv x nv, d qdd / d dq
  Eigen::MatrixXd PhiSt;   // nv x nj, d qdd / d tau
  Eigen::MatrixXd A;       // 2nv x 2nv
  Eigen::MatrixXd B;       // 2nv x nj
  Eigen::MatrixXd Jc;      // m x nv at q0
  Eigen::MatrixXd N;       // 2nv x 2(nv - rank), orthonormal columns
  Eigen::MatrixXd A_m;     // reduced system
  Eigen::MatrixXd B_m;
  Eigen::VectorXd qdd0;    // accelerations at (q0, 0, tau0): ~0 when tau0 holds the posture
};

/// Linearizes and reduces (see above). tau0: joint torques [N m], size nj.
/// @return ok = false (with a message) if M or the enforced part of Jc M^-1 Jc^T is singular
///   at a sample.
/// @throws std::invalid_argument on wrong sizes or fd_step <= 0.
ContactLinearization linearizeContactDynamics(const Model& model, const ContactSet& contacts,
                                              const Eigen::VectorXd& q0,
                                              const Eigen::VectorXd& tau0,
                                              const ContactLinearizationDef& def = {});

}  // namespace pushsim::control
