#include "control/model/spatial_inertia_ops.hpp"

namespace pushsim::control {
namespace {

// inertia of a point mass m at offset d from the reference point
Eigen::Matrix3d pointInertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

SpatialInertia combine(const SpatialInertia& a, const SpatialInertia& b) {
  SpatialInertia out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0.0) return out;
  out.p_BCom = (a.mass * a.p_BCom + b.mass * b.p_BCom) / out.mass;
  out.I_Com = a.I_Com + pointInertia(a.mass, a.p_BCom - out.p_BCom) + b.I_Com +
              pointInertia(b.mass, b.p_BCom - out.p_BCom);
  return out;
}

Eigen::Matrix3d inertiaAboutOrigin(const SpatialInertia& inertia) {
  return inertia.I_Com + pointInertia(inertia.mass, inertia.p_BCom);
}

}  // namespace pushsim::control
