#pragma once
// QP2 of thesis sec. 5.3.3 (eqs. 5.16-5.18): like QP1, but the realised ZMP shift may be
// dZ + S_z with the slack S_z in a box, so the ZMP need not end up exactly centred.
//
// Substitution, re-derived from eq. 5.12 with dZ replaced by dZ + S_z (per axis x, y;
// A := p_xy - a - dZ, a = Z_LIPM of eq. 5.4):
//   p_z f_xy = (p_xy - a - dZ - S_z) f_z + m g (dZ + S_z)
//            = A f_z + m g dZ + m g S_z - W,        W := S_z f_z            (5.17 fixed)
// The printed eq. 5.17 carries +S_z f_z / p_z, which is inconsistent with its own
// +m g S_z / p_z term: replacing dZ by dZ + S_z gives -S_z f_z, replacing it by dZ - S_z
// flips the m g term instead. The bilinear W is relaxed by its McCormick envelope
// (mccormick.hpp, eq. 5.18) over S_z in [S_lo, S_hi] and f_z in [f_lo, f_hi], where
// [f_lo, f_hi] is the range of f_z over the friction pyramid (verticalForceRange()).
//
// Decision variables x = (f_x, f_y, f_z, S_x, S_y). W is eliminated with the relaxed 5.17,
// W = m g (dZ + S_z) + A f_z - p_z f_xy, which maps (f_xy, f_z, S_z) one-to-one onto the
// thesis' (f_z, S_z, W): the same QP, written in the force. The envelope rows become
//   W >= s f_z + phi S_z - s phi :  -p_z f_xy + (A - s) f_z + (m g - phi) S_z >= -m g dZ - s phi
//       for (s, phi) = (S_lo, f_lo), (S_hi, f_hi)
//   W <= s f_z + phi S_z - s phi :   p_z f_xy + (s - A) f_z + (phi - m g) S_z >= s phi + m g dZ
//       for (s, phi) = (S_hi, f_lo), (S_lo, f_hi)
// plus the 6 pyramid rows of eq. 5.14 in f_W and the bounds on f_z and S_z. Cost:
//   f_b^2 + f_t^2 + kappa f_n^2 + slack_weight |S_z|^2 = f_W' R' K R f_W + eps |S_z|^2,
// with K = diag(1, 1, kappa). It is solved by the Goldfarb-Idnani solver (control/qp).
//
// The relaxed optimum need not satisfy W = S_z f_z. qp2Check() measures the gap: the
// force error |W - S_z f_z| / p_z against the unrelaxed 5.17, the pyramid violation of the
// unrelaxed force at the same (f_z, S_z), and the ZMP error of the relaxed force.
//
// Finding: for this problem the envelope is exact in the force. Write q = m g S_z - W, so
// p_z f_xy = A f_z + m g dZ + q. Unrelaxed, q = (m g - f_z) S_z ranges over
// [(m g - f_z) S_lo, (m g - f_z) S_hi]. Relaxed, the envelope rows give
//   q <= m g S - (S_hi f + S f_hi - S_hi f_hi) = (m g - f_hi) S - S_hi (f - f_hi)
//     <= (m g - f) S_hi                    (S <= S_hi and m g - f_hi > 0), and likewise
//   q >= (m g - f_hi) S - S_lo (f - f_hi) >= (m g - f) S_lo.
// So both give the same interval of q, and the SAME set of forces f_W. The relaxation only
// loses the pairing between a force and its slack. A relaxed optimum is therefore feasible
// for the unrelaxed QP2 with the slack it actually realises, S* = dZ_realised - dZ from
// eq. 5.9 (S* lies in the box). solveQp2McCormick() reports that S* as force.S_z. The slack
// the QP returned, with its inconsistent W, is kept in check.S_relaxed, and the gap numbers
// above refer to it. (f_hi < m g holds because of the foot-load cap.)
#include <Eigen/Core>

#include "control/hand/hand_types.hpp"
#include "control/qp/qp_solver.hpp"

namespace pushsim::control {

/// How far a QP2 solution is from the unrelaxed constraints.
struct Qp2Check {
  Eigen::Vector2d S_relaxed = Eigen::Vector2d::Zero();  // the QP's own S_z [m]
  Eigen::Vector2d W = Eigen::Vector2d::Zero();  // the McCormick variable at the solution [N m]
  double line_gap = 0.0;  // max over x, y of |W - S_relaxed f_z| / p_z [N]
  Eigen::Vector3d f_exact_W = Eigen::Vector3d::Zero();  // unrelaxed 5.17 at (f_z, S_relaxed) [N]
  double pyramid_violation = 0.0;  // of f_exact_W against eq. 5.14 [N]
  double zmp_error = 0.0;  // max over x, y of |zmpShift(f_W) - (dZ + S_relaxed)| [m]
  Eigen::Vector2d S_consistent = Eigen::Vector2d::Zero();  // zmpShift(f_W) - dZ [m]
  double slack_box_violation = 0.0;  // how far S_consistent leaves the slack box [m]
};

struct Qp2Result {
  HandForce force;  // f_W, f_C, S_z = check.S_consistent, cost (force part only)
  Qp2Check check;
};

/// Preallocated QP data for QP2; one per thread.
struct Qp2Workspace {
  QpProblem qp;
  QpWorkspace ws;
  QpResult result;
  QpSettings settings;
};

Qp2Workspace makeQp2Workspace();

/// Solves the McCormick-relaxed QP2. Never throws or allocates.
Qp2Result solveQp2McCormick(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                            const SlackBox& slack, const ContactCandidate& contact,
                            Qp2Workspace& workspace);

/// The unrelaxed check of a force f_W paired with the slack S_relaxed
/// (used by solveQp2McCormick()).
Qp2Check qp2Check(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                  const SlackBox& slack, const ContactCandidate& contact,
                  const Eigen::Vector3d& f_W, const Eigen::Vector2d& S_relaxed);

}  // namespace pushsim::control
