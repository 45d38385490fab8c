#pragma once
// Eigen <-> Bullet conversions, private to engine/world.
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pushsim::engine {

inline btVector3 toBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d toEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btQuaternion toBulletQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

inline btTransform toBullet(const Eigen::Isometry3d& X) {
  return btTransform(toBulletQuat(X.linear()), toBullet(Eigen::Vector3d(X.translation())));
}

inline Eigen::Isometry3d toEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btQuaternion q = X.getRotation();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = toEigen(X.getOrigin());
  return out;
}

}  // namespace pushsim::engine
