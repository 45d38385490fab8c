#pragma once
// The swing sole's reference from lift-off to touchdown and beyond (thesis sec. 4.4,
// CONTROL_NOTES §3): the sole stays flat, travels from its lift-off pose to its target, and
// lands with a non-zero downward velocity so that contact is made robustly even when the
// ground is met a little late. Time t is measured from the planned lift-off; T is the planned
// swing duration, so the planned touchdown is at t = T.
//
// Horizontal position and yaw: one quintic (zero velocity and acceleration at both ends) over
// the window [horizontal_begin T, horizontal_end T], constant outside it. The foot first lifts
// vertically, so the sole's edge does not scuff the ground, and it comes down vertically over
// the last part, so a touchdown anywhere in that part (and every late one) lands on the
// planned foothold.
//
// Height, in pieces (h = lift_height, v = touchdown_velocity):
//   rise     [0, t_apex]:  0 -> h, velocity 0 at both ends, acceleration 0 at both ends
//   descent  [t_apex, T]:  h -> 0, velocity 0 -> -v, acceleration 0 at both ends
//   overrun  [T, t_stop]:  -v (t - T): straight on at the touchdown velocity, below the ground
//   hold     [t_stop, oo): -max_depth (0 when v = 0: then t_stop = T)
// The descent lasts t_d = min(T / 2, 2.5 h / v) and t_apex = T - t_d. With u the descent's
// normalized time and w = v t_d / h, the descent is z = h (1 - S(u) + w q(u)), where S is the
// quintic smoothstep and q = u^3 (1 - u)(4 - 3u); its velocity is h/t_d u^2 (-30 (1 - u)^2
// + w (12 - 28 u + 15 u^2)), which is <= 0 on [0, 1] exactly when w <= 5/2. Hence the bound on
// t_d: the apex is the highest point, and 0 < z < h on (0, t_apex) and (t_apex, T) for every T
// (long swings rise more slowly instead of bulging above the apex).
//
// Continuity: position, velocity and acceleration are continuous for all t >= 0, including at
// lift-off (from a sole at rest), at the apex and at T (the descent ends with zero
// acceleration, so the acceleration jump at T is zero). Jerk jumps at the piece boundaries.
// The one discontinuity is at t_stop = T + max_depth / v, where the velocity steps from -v to 0
// (a reference that has gone max_depth below the ground with no contact is not going to find
// it by going further; with the defaults of both Defs, the contact estimator reports the
// touchdown missing at that very moment, 0.3 s after T).
#include "control/walking/sole_pose.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pushsim::control {

struct SwingDef {
  double lift_height = 0.05;         // apex of the sole above the ground [m], > 0
  double touchdown_velocity = 0.1;   // downward sole speed at the planned touchdown [m/s], >= 0
  // the horizontal motion and the yaw happen over [begin T, end T]: 0 <= begin < end <= 1 [-].
  // In a 0.8 s swing the sole is 8 mm up when it starts moving forward, and it comes down
  // vertically over the last 16 mm (0.12 s)
  double horizontal_begin = 0.15;
  double horizontal_end = 0.85;
  // after a late touchdown the reference goes on descending to this depth below the ground,
  // then holds [m], >= 0. 0.03 m at 0.1 m/s is 0.3 s of lateness
  double max_depth = 0.03;
};

SwingDef defaultSwingDef();

/// @throws std::invalid_argument naming the field (SwingDef.lift_height, ...) if a value is
///   not finite or out of the range given beside it.
void validateSwingDef(const SwingDef& def);

/// Where the pieces of a swing of duration T begin and end, from lift-off [s].
struct SwingTiming {
  double duration = 0.0;          // T: planned touchdown [s]
  double t_apex = 0.0;            // end of the rise, start of the descent [s]
  double t_horizontal_begin = 0;  // start of the horizontal motion and yaw [s]
  double t_horizontal_end = 0;    // end of the horizontal motion and yaw [s]
  double t_stop = 0.0;            // the overrun reaches max_depth and holds [s], >= T
};

/// @pre def is valid. @throws std::invalid_argument if T is not finite and positive.
SwingTiming swingTiming(const SwingDef& def, double T);

enum class SwingStage {
  Rise = 0,     // [0, t_apex): lifting (also before lift-off, t < 0: the lift-off pose at rest)
  Descent = 1,  // [t_apex, T)
  Overrun = 2,  // [T, t_stop): past the planned touchdown, still descending at -v
  Hold = 3,     // [t_stop, oo): held max_depth below the ground
};

const char* toString(SwingStage stage);

/// The reference of the flat swing sole S at one instant. The sole's rotation is yaw about
/// world z, its angular velocity and acceleration are along world z.
struct SwingReference {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // sole origin, world [m]; z = 0 is the ground
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // its velocity, world [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  // its acceleration, world [m/s^2]
  double yaw = 0.0;       // heading of S's x axis about world z, in (-pi, pi] [rad]
  double yaw_rate = 0.0;  // [rad/s]
  double yaw_acc = 0.0;   // [rad/s^2]
  SwingStage stage = SwingStage::Rise;

  /// R_WS: the rotation of S in world.
  Eigen::Matrix3d R_W() const {
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  /// Angular velocity of S in world [rad/s].
  Eigen::Vector3d w_W() const { return {0.0, 0.0, yaw_rate}; }
  /// Angular acceleration of S in world [rad/s^2].
  Eigen::Vector3d dw_W() const { return {0.0, 0.0, yaw_acc}; }
  /// X_WS: the pose of S in world.
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R_W();
    X.translation() = p_W;
    return X;
  }
};

/// The swing sole's reference at time t [s] after the planned lift-off, for a swing of
/// duration T [s] from the lift-off pose `from` to the target `to`. The yaw turns the short way
/// (wrapAngle of the difference), so 3.1 -> -3.1 rad turns by +0.083 rad. At and after
/// horizontal_end T the horizontal pose is exactly `to`; before horizontal_begin T exactly
/// `from`. Plain function, no allocation.
/// @pre def is valid (validateSwingDef) and t is finite.
/// @throws std::invalid_argument if T is not finite and positive.
SwingReference swingReference(const SwingDef& def, const SolePose2& from, const SolePose2& to,
                              double T, double t);

}  // namespace pushsim::control
