#include "control/hand/friction_pyramid.hpp"

#include <algorithm>
#include <cmath>

namespace pushsim::control {

double pyramidViolation(const ContactCandidate& contact, const Eigen::Vector3d& f_W) {
  const Eigen::Vector3d f_C = contact.R_CW * f_W;
  const double mu_fn = contact.mu * f_C.z();
  return std::max({0.0, std::abs(f_C.x()) - mu_fn, std::abs(f_C.y()) - mu_fn, -f_C.z(),
                   f_C.z() - contact.fn_max});
}

VerticalRange verticalForceRange(const HandDef& def, const ContactCandidate& contact) {
  // f_z = R(0,2) f_b + R(1,2) f_t + R(2,2) f_n is extreme at f_n = fn_max with the
  // tangential parts at +-mu f_n, or at the apex f = 0
  const Eigen::Matrix3d& R = contact.R_CW;
  const double spread = contact.mu * (std::abs(R(0, 2)) + std::abs(R(1, 2)));
  VerticalRange range;
  range.hi = std::max(0.0, contact.fn_max * (R(2, 2) + spread));
  range.lo = std::min(0.0, contact.fn_max * (R(2, 2) - spread));
  range.hi = std::min(range.hi, def.mass * def.gravity - def.min_foot_load);
  return range;
}

void writePyramidRows(const ContactCandidate& contact, Eigen::MatrixXd& C, Eigen::VectorXd& d,
                      int r0) {
  const Eigen::Matrix3d& R = contact.R_CW;
  const double mu = contact.mu;
  // |f_b| <= mu f_n, |f_t| <= mu f_n, 0 <= f_n <= fn_max, with f_C = R f_W
  for (int c = 0; c < 3; ++c) {
    C(r0 + 0, c) = mu * R(2, c) - R(0, c);
    C(r0 + 1, c) = mu * R(2, c) + R(0, c);
    C(r0 + 2, c) = mu * R(2, c) - R(1, c);
    C(r0 + 3, c) = mu * R(2, c) + R(1, c);
    C(r0 + 4, c) = R(2, c);
    C(r0 + 5, c) = -R(2, c);
  }
  d.segment<5>(r0).setZero();
  d(r0 + 5) = -contact.fn_max;
}

}  // namespace pushsim::control
