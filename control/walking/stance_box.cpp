#include "control/walking/stance_box.hpp"

#include <algorithm>
#include <cmath>

namespace pushsim::control {

StanceBox stanceBox(const SolePose2 soles[2], const SoleRectangle& sole, double scale) {
  StanceBox b;
  const SolePose2& L = soles[0];
  const SolePose2& R = soles[1];
  b.frame.yaw = L.yaw + 0.5 * wrapAngle(R.yaw - L.yaw);
  b.frame.p_W = 0.5 * (L.p_W + R.p_W);
  const Eigen::Vector2d ctr_S = sole.center();
  const Eigen::Vector2d half_S(0.5 * scale * (sole.x_max - sole.x_min), 0.5 * scale * (sole.y_max - sole.y_min));
  const Eigen::Matrix2d R_BW = Eigen::Rotation2Dd(-b.frame.yaw).toRotationMatrix();
  b.x_lo = -1e300;
  b.x_hi = 1e300;
  b.y_lo = 1e300;
  b.y_hi = -1e300;
  for (int s = 0; s < 2; ++s) {
    const Eigen::Matrix2d R_BS = R_BW * Eigen::Rotation2Dd(soles[s].yaw).toRotationMatrix();
    const Eigen::Vector2d o_B = R_BW * (soles[s].p_W - b.frame.p_W);
    double lo = 1e300, hi = -1e300;
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        const Eigen::Vector2d p = o_B + R_BS * (ctr_S + Eigen::Vector2d(sx * half_S.x(), sy * half_S.y()));
        lo = std::min(lo, p.x());
        hi = std::max(hi, p.x());
        b.y_lo = std::min(b.y_lo, p.y());
        b.y_hi = std::max(b.y_hi, p.y());
      }
    }
    b.x_lo = std::max(b.x_lo, lo);
    b.x_hi = std::min(b.x_hi, hi);
    b.y_centre[s] = (o_B + R_BS * ctr_S).y();
  }
  if (b.x_hi < b.x_lo) b.x_lo = b.x_hi = 0.5 * (b.x_lo + b.x_hi);
  return b;
}

bool insideStanceBox(const StanceBox& box, const Eigen::Vector2d& p_W, double scale) {
  const Eigen::Vector2d p = box.frame.toSole(p_W);
  const double cx = 0.5 * (box.x_lo + box.x_hi), cy = 0.5 * (box.y_lo + box.y_hi);
  return std::abs(p.x() - cx) <= 0.5 * scale * (box.x_hi - box.x_lo) &&
         std::abs(p.y() - cy) <= 0.5 * scale * (box.y_hi - box.y_lo);
}

}  // namespace pushsim::control
