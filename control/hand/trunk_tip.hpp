#pragma once
// How fast, and how far, the trunk tips towards the wall (docs/hand.md sec. 14).
//
// Pushed towards the wall while it stands on the far foot, the walk's upper body turns over
// towards the wall (the chest into its roll stop, the pelvis after it) while the CoM hardly
// moves. The LIPM's slack (eq. 5.10) reads the CoM, so it grows only once the fall is under
// way: in the probe of sec. 14 the forearm met the wall 0.45 s after the slack first passed
// 1 mm. The trunk's own turn shows the fall at once. This is the measure the hand's tip trigger
// (hand_tip_rate, hand_tip_angle) reads.
#include <Eigen/Core>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

struct TrunkTip {
  // the lean of the trunk frame's z axis towards the wall from upright, asin(z_trunk . -n)
  // [rad], n the wall's horizontal normal; 0 upright, pi/2 lying towards the wall
  double angle = 0.0;
  // how fast the tip of that unit z axis moves towards the wall, d/dt sin(angle) =
  // w . (n x z_trunk) [1/s]: near upright the angle's own rate [rad/s], and free of the
  // 1 / cos(angle) of d(angle)/dt towards lying down
  double rate = 0.0;
};

/// @param trunk_frame the frame whose body's turn counts (robot.yaml's trunk, "chest")
/// @param v Model conventions (the base's twist in the base frame) [m/s, rad/s]
/// @param normal_W the wall's normal, out of the wall towards the robot (any length)
/// @pre forwardKinematics(model, data, q) for the q that v belongs to. A normal with no
///   horizontal part (a floor) gives {0, 0}. Does not allocate: the trunk's angular
///   velocity sums the joints' motion subspaces in data.J_W along its chain.
TrunkTip trunkTip(const Model& model, const Data& data, int trunk_frame, const Eigen::VectorXd& v,
                  const Eigen::Vector3d& normal_W);

}  // namespace pushsim::control
