#pragma once
// Rotation helpers on SO(3): exponential and logarithm maps for rotation matrices and unit
// quaternions. Rotation vectors w are axis * angle [rad]; exp(w) rotates by |w| about w.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pushsim::control {

/// Skew-symmetric matrix [w]x with [w]x u = w x u.
Eigen::Matrix3d skew(const Eigen::Vector3d& w);

/// Rotation matrix exp([w]x) (Rodrigues), accurate also for |w| -> 0.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& w);

/// Rotation vector w with expSO3(w) = R and |w| <= pi.
/// @pre R is a rotation matrix (orthonormal, det +1).
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);

/// Unit quaternion of the rotation exp([w]x), accurate also for |w| -> 0.
Eigen::Quaterniond quatExp(const Eigen::Vector3d& w);

/// Rotation vector w of a unit quaternion, |w| <= pi (q and -q give the same w).
/// @pre q has unit norm.
Eigen::Vector3d quatLog(const Eigen::Quaterniond& q);

/// Rotation about the unit axis a by angle theta [rad]: expSO3(a * theta).
/// @pre |a| = 1.
Eigen::Matrix3d axisAngleRotation(const Eigen::Vector3d& a, double theta);

}  // namespace pushsim::control
