#pragma once
// QP1 of thesis sec. 5.3.3 (eqs. 5.12-5.15): the hand force that shifts the ZMP by exactly
// dZ, inside the friction pyramid, minimizing f_b^2 + f_t^2 + kappa f_n^2.
//
// By eq. 5.12 every admissible force lies on the line f_W(f_z) = u_W + v_W f_z, so QP1 has
// ONE unknown, f_z. In the contact frame f_C(f_z) = alpha + beta f_z with alpha = R_CW u_W,
// beta = R_CW v_W, and
//   cost(f_z) = h f_z^2 + 2 l f_z + c0,  h = beta_b^2 + beta_t^2 + kappa beta_n^2 > 0
// (beta has unit z component, so beta != 0, and kappa > 0). Each pyramid row of eq. 5.14,
// and the foot-load limit f_z <= m g - min_foot_load, is a half-line c_i f_z >= e_i:
//   (mu beta_n -+ beta_b) f_z >= +-alpha_b - mu alpha_n       (|f_b| <= mu f_n)
//   (mu beta_n -+ beta_t) f_z >= +-alpha_t - mu alpha_n       (|f_t| <= mu f_n)
//    beta_n f_z >= -alpha_n,  -beta_n f_z >= alpha_n - fn_max (0 <= f_n <= fn_max)
//   -f_z >= -(m g - min_foot_load)
// Their intersection is an interval [lo, hi] (empty: infeasible). A strictly convex scalar
// quadratic over an interval is minimized at clamp(-l/h, lo, hi): this closed form IS the
// KKT solution of QP1, not an approximation, and costs ~20 flops instead of a QP solve.
// The tests check it against the Goldfarb-Idnani solver on the same 1-D problem and
// against a brute-force scan over f_z.
#include <array>

#include <Eigen/Core>

#include "control/hand/hand_types.hpp"
#include "control/hand/zmp_shift.hpp"

namespace pushsim::control {

/// QP1 reduced to f_z: minimize h f_z^2 + 2 l f_z + c0 subject to c[i] f_z >= e[i].
struct Qp1Scalar {
  static constexpr int kRows = 7;
  ForceLine line;          // eq. 5.12
  Eigen::Vector3d alpha_C; // R_CW u_W [N]
  Eigen::Vector3d beta_C;  // R_CW v_W [-]
  double h = 0.0;          // [-]
  double l = 0.0;          // [N]
  double c0 = 0.0;         // [N^2]
  std::array<double, kRows> c{};  // [-]
  std::array<double, kRows> e{};  // [N]
};

/// @pre checkHandInputs(def, com, dZ, contact) == nullptr
Qp1Scalar qp1Scalar(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                    const ContactCandidate& contact);

/// The closed-form solve of a QP1 built by qp1Scalar() (no input checks).
/// @param row_tol allowed row violation [N] (rounding; solveQp1 uses 1e-9 (1 + fn_max))
HandForce solveQp1Scalar(const Qp1Scalar& s, double row_tol);

/// Solves QP1. Never throws or allocates; bad inputs give InvalidInput naming the field.
HandForce solveQp1(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                   const ContactCandidate& contact);

}  // namespace pushsim::control
