#include "control/hand/force_qp1.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pushsim::control {

Qp1Scalar qp1Scalar(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                    const ContactCandidate& contact) {
  Qp1Scalar s;
  s.line = forceLine(def, com, dZ, contact.p_WC);
  s.alpha_C.noalias() = contact.R_CW * s.line.u_W;
  s.beta_C.noalias() = contact.R_CW * s.line.v_W;
  const Eigen::Vector3d& al = s.alpha_C;
  const Eigen::Vector3d& be = s.beta_C;
  const double k = def.kappa;
  s.h = be.x() * be.x() + be.y() * be.y() + k * be.z() * be.z();
  s.l = al.x() * be.x() + al.y() * be.y() + k * al.z() * be.z();
  s.c0 = al.x() * al.x() + al.y() * al.y() + k * al.z() * al.z();
  const double mu = contact.mu;
  // eq. 5.14 row by row, then the foot-load limit
  s.c = {mu * be.z() - be.x(), mu * be.z() + be.x(), mu * be.z() - be.y(),
         mu * be.z() + be.y(), be.z(),              -be.z(),
         -1.0};
  s.e = {al.x() - mu * al.z(),  -al.x() - mu * al.z(), al.y() - mu * al.z(),
         -al.y() - mu * al.z(), -al.z(),               al.z() - contact.fn_max,
         -(def.mass * def.gravity - def.min_foot_load)};
  return s;
}

HandForce solveQp1Scalar(const Qp1Scalar& s, double row_tol) {
  HandForce out;
  // intersect the half-lines c f >= e into [lo, hi]
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  // |c| this small is a row parallel to the line: then it holds everywhere or nowhere
  constexpr double kParallel = 1e-12;
  for (int i = 0; i < Qp1Scalar::kRows; ++i) {
    const double c = s.c[static_cast<std::size_t>(i)];
    const double e = s.e[static_cast<std::size_t>(i)];
    if (c > kParallel) {
      lo = std::max(lo, e / c);
    } else if (c < -kParallel) {
      hi = std::min(hi, e / c);
    } else if (e > row_tol) {
      out.status = HandStatus::Infeasible;
      return out;
    }
  }
  if (lo > hi + row_tol) {
    out.status = HandStatus::Infeasible;
    return out;
  }
  const double f_z = lo > hi ? 0.5 * (lo + hi) : std::clamp(-s.l / s.h, lo, hi);
  out.status = HandStatus::Optimal;
  out.f_W = s.line.u_W + s.line.v_W * f_z;
  out.f_C = s.alpha_C + s.beta_C * f_z;
  out.cost = (s.h * f_z + 2.0 * s.l) * f_z + s.c0;
  return out;
}

HandForce solveQp1(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                   const ContactCandidate& contact) {
  if (const char* field = checkHandInputs(def, com, dZ, contact)) {
    HandForce out;
    out.status = HandStatus::InvalidInput;
    out.invalid_field = field;
    return out;
  }
  return solveQp1Scalar(qp1Scalar(def, com, dZ, contact), 1e-9 * (1.0 + contact.fn_max));
}

}  // namespace pushsim::control
