#pragma once
// Spatial (6D) algebra used by the dynamics algorithms. A spatial vector is
// (linear; angular), the order of the generalized velocity v (model.hpp).
// - A motion (twist) m = (v_o; w): w the angular velocity, v_o the velocity of the body-fixed
//   point that currently coincides with the reference point o.
// - A force (wrench) f = (f; n_o): force, and moment about o.
// The algorithms in control/model express every spatial quantity in world axes about one
// reference point per evaluation (Data::p_WRef), so no spatial transform is ever needed
// between bodies: only positions relative to that point.
#include <Eigen/Core>

namespace pushsim::control {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

namespace spatial {

/// Motion cross product a x b (the derivative of b moving with twist a).
inline Vector6d crossMotion(const Vector6d& a, const Vector6d& b) {
  Vector6d out;
  out.head<3>() = a.tail<3>().cross(b.head<3>()) + a.head<3>().cross(b.tail<3>());
  out.tail<3>() = a.tail<3>().cross(b.tail<3>());
  return out;
}

/// Force cross product a x* f = -(a x)^T f.
inline Vector6d crossForce(const Vector6d& a, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = a.tail<3>().cross(f.head<3>());
  out.tail<3>() = a.tail<3>().cross(f.tail<3>()) + a.head<3>().cross(f.head<3>());
  return out;
}

/// Spatial inertia about a reference point o, in compact form:
/// mass m, first moment h = m c (c the CoM relative to o), rotational inertia I_o about o.
/// As a 6x6 matrix acting on (v_o; w): [[m I, -[h]x], [[h]x, I_o]].
struct Inertia {
  double m = 0.0;                                // [kg]
  Eigen::Vector3d h = Eigen::Vector3d::Zero();   // [kg m]
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();   // [kg m^2], symmetric

  /// Momentum (linear; angular about o) of this inertia moving with twist v.
  Vector6d operator*(const Vector6d& v) const {
    Vector6d out;
    out.head<3>() = m * v.head<3>() + v.tail<3>().cross(h);
    out.tail<3>() = h.cross(v.head<3>()) + I * v.tail<3>();
    return out;
  }

  Inertia& operator+=(const Inertia& other) {
    m += other.m;
    h += other.h;
    I += other.I;
    return *this;
  }

  void setZero() {
    m = 0.0;
    h.setZero();
    I.setZero();
  }

  /// The 6x6 matrix form.
  Matrix6d matrix() const {
    Matrix6d out;
    const Eigen::Matrix3d H = (Eigen::Matrix3d() << 0.0, -h.z(), h.y(), h.z(), 0.0, -h.x(),
                               -h.y(), h.x(), 0.0).finished();
    out.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    out.topRightCorner<3, 3>() = -H;
    out.bottomLeftCorner<3, 3>() = H;
    out.bottomRightCorner<3, 3>() = I;
    return out;
  }
};

}  // namespace spatial
}  // namespace pushsim::control
