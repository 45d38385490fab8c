#pragma once
// The linearized friction cone ("friction pyramid") of thesis eq. 5.14 in the contact frame
// f_C = R_CW f_W = [f_b, f_t, f_n]:
//   |f_b| <= mu f_n,  |f_t| <= mu f_n,  0 <= f_n <= fn_max.
#include <Eigen/Core>

#include "control/hand/hand_types.hpp"

namespace pushsim::control {

/// Worst violation of the pyramid (eq. 5.14) by f_W [N]: the largest of |f_b| - mu f_n,
/// |f_t| - mu f_n, -f_n and f_n - fn_max, or 0 when f_W is inside.
double pyramidViolation(const ContactCandidate& contact, const Eigen::Vector3d& f_W);

/// Range of f_z = e_z' f_W over the pyramid with 0 <= f_n <= fn_max, further capped by
/// the foot-load limit f_z <= m g - min_foot_load. Used as the McCormick box of QP2.
struct VerticalRange {
  double lo = 0.0;  // [N]
  double hi = 0.0;  // [N]
};
VerticalRange verticalForceRange(const HandDef& def, const ContactCandidate& contact);

/// Writes the 6 rows of eq. 5.14 as C(r0 .. r0+5, 0..2) f_W >= d(r0 .. r0+5), in the order
/// f_b <= mu f_n, -f_b <= mu f_n, f_t <= mu f_n, -f_t <= mu f_n, f_n >= 0, f_n <= fn_max.
/// Other columns of those rows are left untouched.
/// @pre C has >= 3 columns and >= r0 + 6 rows, d >= r0 + 6 entries
void writePyramidRows(const ContactCandidate& contact, Eigen::MatrixXd& C, Eigen::VectorXd& d,
                      int r0);

}  // namespace pushsim::control
