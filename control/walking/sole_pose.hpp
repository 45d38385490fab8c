#pragma once
// The two vocabulary types of the walking stack (thesis ch. 4): which foot, and where a sole
// stands on the ground. Every walking layer (footstep plans, ZMP reference, swing
// trajectories, contact estimation) speaks in them.
//
// A sole frame on flat ground z = 0 is fully given by its origin in the ground plane and its
// yaw: the sole is flat, so roll = pitch = 0 and the origin's height is 0.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace pushsim::control {

enum class Side { Left = 0, Right = 1 };

inline Side otherSide(Side s) { return s == Side::Left ? Side::Right : Side::Left; }
inline const char* toString(Side s) { return s == Side::Left ? "left" : "right"; }
/// 0 for left, 1 for right: the index of per-foot arrays.
inline int index(Side s) { return static_cast<int>(s); }

/// Pose of a sole frame S lying flat on the ground.
struct SolePose2 {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  // origin of S in the ground plane, world [m]
  double yaw = 0.0;                               // heading of S's x axis about world z [rad]

  /// A point given in sole coordinates (x forward, y left, on the ground) in world [m].
  Eigen::Vector2d toWorld(const Eigen::Vector2d& p_S) const {
    return p_W + Eigen::Rotation2Dd(yaw) * p_S;
  }
  /// A world point in sole coordinates [m].
  Eigen::Vector2d toSole(const Eigen::Vector2d& p_W_point) const {
    return Eigen::Rotation2Dd(-yaw) * (p_W_point - p_W);
  }
  /// The 3D pose of S: on z = 0, rotated by yaw about z.
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation() << p_W.x(), p_W.y(), 0.0;
    return X;
  }
};

/// The contact patch of a sole, in its own frame: x forward, y left [m]. Our humanoid's is
/// x in [-0.07, 0.15], y in [-0.05, 0.05] (docs/humanoid.md); a robot's comes from the
/// bottom face of its foot collision box.
struct SoleRectangle {
  double x_min = -0.07, x_max = 0.15;  // [m]
  double y_min = -0.05, y_max = 0.05;  // [m]

  Eigen::Vector2d center() const { return {0.5 * (x_min + x_max), 0.5 * (y_min + y_max)}; }
};

/// The angle a wrapped to (-pi, pi] [rad].
inline double wrapAngle(double a) {
  const double w = std::remainder(a, 2.0 * M_PI);
  return w <= -M_PI ? w + 2.0 * M_PI : w;
}

}  // namespace pushsim::control
