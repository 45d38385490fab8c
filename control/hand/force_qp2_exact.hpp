#pragma once
// QP2 without the McCormick relaxation: an exact convex reformulation (pushsim's, not the
// thesis'). Per axis, the unrelaxed eq. 5.17 reads (A := p_xy - a - dZ, see force_qp2.hpp)
//   p_z f_xy = A f_z + m g dZ + (m g - f_z) S_z.
// The foot-load limit keeps m g - f_z >= min_foot_load > 0, so S_z in [S_lo, S_hi] is
// equivalent to
//   (m g - f_z) S_lo <= p_z f_xy - A f_z - m g dZ <= (m g - f_z) S_hi,
// i.e. to two inequalities LINEAR in the force:
//    p_z f_xy + (S_lo - A) f_z >=  m g (dZ + S_lo)
//   -p_z f_xy + (A - S_hi) f_z >= -m g (dZ + S_hi)
// The bilinear term is an artifact of using (f_z, S_z) as unknowns: the set of forces it
// describes is a polyhedron. So QP2 is the convex QP in f_W alone
//   minimize f_b^2 + f_t^2 + kappa f_n^2
//   s.t. eq. 5.14, the 4 rows above, f_z <= m g - min_foot_load
// solved exactly by the Goldfarb-Idnani solver; S_z = (p_z f_xy - A f_z - m g dZ)/(m g - f_z)
// is recovered afterwards and the ZMP shift of eq. 5.9 is exactly dZ + S_z. Its feasible set
// is the McCormick one minus the points with W != S_z f_z, so it succeeds at most as often
// as the relaxation, at a cost at least as high, and never violates the unrelaxed model.
#include <Eigen/Core>

#include "control/hand/hand_types.hpp"
#include "control/qp/qp_solver.hpp"

namespace pushsim::control {

/// Preallocated QP data for the exact QP2; one per thread.
struct Qp2ExactWorkspace {
  QpProblem qp;
  QpWorkspace ws;
  QpResult result;
  QpSettings settings;
};

Qp2ExactWorkspace makeQp2ExactWorkspace();

/// Solves QP2 exactly (no relaxation). Never throws or allocates.
HandForce solveQp2Exact(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                        const SlackBox& slack, const ContactCandidate& contact,
                        Qp2ExactWorkspace& workspace);

}  // namespace pushsim::control
