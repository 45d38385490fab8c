#include "control/model/so3.hpp"

#include <cmath>

namespace pushsim::control {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return S;
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& w) {
  const double t2 = w.squaredNorm();
  // R = I + a [w]x + b [w]x^2 with a = sin(t)/t, b = (1 - cos t)/t^2; Taylor series
  // below t ~ 1e-4 where the closed forms lose digits
  double a = 0.0;
  double b = 0.0;
  if (t2 < 1e-8) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    const double t = std::sqrt(t2);
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  const Eigen::Matrix3d W = skew(w);
  return Eigen::Matrix3d::Identity() + a * W + b * (W * W);
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  // through the quaternion: robust near 0 and pi alike
  return quatLog(Eigen::Quaterniond(R));
}

Eigen::Quaterniond quatExp(const Eigen::Vector3d& w) {
  const double t2 = w.squaredNorm();
  double c = 0.0;  // cos(t/2)
  double s = 0.0;  // sin(t/2) / t
  if (t2 < 1e-8) {
    c = 1.0 - t2 / 8.0;
    s = 0.5 - t2 / 48.0;
  } else {
    const double t = std::sqrt(t2);
    c = std::cos(0.5 * t);
    s = std::sin(0.5 * t) / t;
  }
  return Eigen::Quaterniond(c, s * w.x(), s * w.y(), s * w.z());
}

Eigen::Vector3d quatLog(const Eigen::Quaterniond& q) {
  // q and -q are the same rotation: pick w >= 0 so that the angle is in [0, pi]
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d u = sign * q.vec();
  const double c = sign * q.w();
  const double s2 = u.squaredNorm();
  if (s2 < 1e-16) {
    // angle = 2 atan(s / c) ~ 2 s / c (1 - s^2 / (3 c^2))
    return (2.0 / c) * (1.0 - s2 / (3.0 * c * c)) * u;
  }
  const double s = std::sqrt(s2);
  return (2.0 * std::atan2(s, c) / s) * u;
}

Eigen::Matrix3d axisAngleRotation(const Eigen::Vector3d& a, double theta) {
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  const double t = 1.0 - c;
  // Rodrigues with a unit axis: R = c I + s [a]x + (1 - c) a a^T
  Eigen::Matrix3d R;
  R(0, 0) = c + t * a.x() * a.x();
  R(1, 1) = c + t * a.y() * a.y();
  R(2, 2) = c + t * a.z() * a.z();
  const double txy = t * a.x() * a.y();
  const double txz = t * a.x() * a.z();
  const double tyz = t * a.y() * a.z();
  R(0, 1) = txy - s * a.z();
  R(1, 0) = txy + s * a.z();
  R(0, 2) = txz + s * a.y();
  R(2, 0) = txz - s * a.y();
  R(1, 2) = tyz - s * a.x();
  R(2, 1) = tyz + s * a.x();
  return R;
}

}  // namespace pushsim::control
