#pragma once
// Random inputs for the hand-contact tests.
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "control/hand/hand_types.hpp"

namespace pushsim::control::testing {

/// A uniformly random rotation (from a random unit quaternion).
inline Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> N01(0.0, 1.0);
  Eigen::Quaterniond q(N01(rng), N01(rng), N01(rng), N01(rng));
  q.normalize();
  return q.toRotationMatrix();
}

/// A contact frame whose normal is the given unit vector, tangents rotated by psi.
inline Eigen::Matrix3d frameWithNormal(const Eigen::Vector3d& n, double psi) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t0 = n.cross(helper).normalized();
  const Eigen::Vector3d b = std::cos(psi) * t0 + std::sin(psi) * n.cross(t0);
  Eigen::Matrix3d R;
  R.row(0) = b.transpose();
  R.row(1) = n.cross(b).transpose();
  R.row(2) = n.transpose();
  return R;
}

/// One random problem of the kind the benchmark draws: a wall point to the side, a
/// normal on the robot-facing hemisphere, random mu, dZ and CoM acceleration.
struct RandomHandCase {
  ComState com;
  ContactCandidate contact;
  Eigen::Vector2d dZ;
};

inline RandomHandCase randomHandCase(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  RandomHandCase c;
  c.com.p_WCom = Eigen::Vector3d(0.1 * U(rng), 0.1 * U(rng), 0.7 + 0.2 * U01(rng));
  c.com.a_WCom_xy = Eigen::Vector2d(2.0 * U(rng), 2.0 * U(rng));
  c.contact.p_WC = Eigen::Vector3d(0.3 * U(rng), 0.5 + 0.1 * U(rng), 0.8 + 0.4 * U01(rng));
  Eigen::Vector3d n(0.7 * U(rng), -U01(rng), 0.7 * U(rng));
  n.normalize();
  c.contact.R_CW = frameWithNormal(n, 6.283185307179586 * U01(rng));
  c.contact.mu = 0.1 + 0.9 * U01(rng);
  c.contact.fn_max = 100.0 + 200.0 * U01(rng);
  c.dZ = Eigen::Vector2d(0.05 * U(rng), 0.05 * U(rng));
  return c;
}

}  // namespace pushsim::control::testing
