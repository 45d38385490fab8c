#pragma once
// A swing whose target moves in flight (the MPC replans the footstep every period): the
// horizontal position and yaw are re-planned from the reference's state at that instant,
// position, velocity and acceleration, by a quintic that arrives at the new target at rest at
// the end of the swing's horizontal window (swing_trajectory.hpp), so the sole reference stays
// C2 through every move. The height profile is not touched.
//
// Before the horizontal window begins the swing holds its lift-off pose whatever the target,
// so a target moved then needs no re-plan: swingReference() with the new target is already
// continuous. After the window has ended the foot is coming down vertically, and a target
// moved then would have to jump: the caller freezes the target before that.
#include "control/walking/sole_pose.hpp"
#include "control/walking/swing_trajectory.hpp"

#include <Eigen/Core>

namespace pushsim::control {

/// The re-planned horizontal motion: per coordinate (x, y, yaw) a quintic in s = t - t0.
struct SwingRetarget {
  bool active = false;
  double t0 = 0.0;  // re-planned at, from the planned lift-off [s]
  double t1 = 0.0;  // arrives at, from the planned lift-off [s], > t0
  Eigen::Matrix<double, 3, 6> c = Eigen::Matrix<double, 3, 6>::Zero();  // rows x, y, yaw
  SolePose2 to;     // the target it arrives at (yaw unwrapped next to the start's)
};

/// The re-plan at time t [s from lift-off] from the reference `now` (evaluated at t) to the
/// target `to`, arriving at t1 [s from lift-off] with zero velocity and acceleration. The yaw
/// turns the short way. No allocation. @pre t < t1.
SwingRetarget retargetSwing(const SwingReference& now, double t, const SolePose2& to, double t1);

/// Overwrites the horizontal position, yaw and their rates in `ref` (a swingReference at t)
/// by the re-plan's, for t >= r.t0; after t1 the target at rest. Inactive: leaves ref alone.
void applySwingRetarget(const SwingRetarget& r, double t, SwingReference& ref);

}  // namespace pushsim::control
