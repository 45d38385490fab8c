#pragma once
// The part of the MPC's ZMP slack that a hand on the wall can give (docs/hand.md sec. 13).
//
// Eq. 5.12 at f_z = 0 (no vertical friction): the hand force that shifts the ZMP by dZ is
// f_xy = m g dZ / p_z, parallel to dZ. A wall can only push, along its normal n (out of the
// wall, towards the robot), so a shift it can give has dZ . n >= 0. The slack of a sample
// that points along the wall (walking fast past it, the ZMP ahead of the sole) or into it is
// nothing the hand can do, and sending the hand for it costs the reach's swing and a palm
// fixed on the wall while the body walks on. This measure is what Alg. 1's "slack > 0" tests
// when `hand_slack_axis: wall`.
#include <Eigen/Core>

namespace pushsim::control {

/// max over samples i of max(0, S_i . n_xy / |n_xy|) [m]; 0 when n has no horizontal part
/// (a wall's normal is horizontal, a floor's is not, and a floor cannot shift the ZMP).
/// @param slack_W 2 x N, the MPC's S_i [m]; @param normal_W out of the wall (any length)
double slackTowardsNormal(const Eigen::Ref<const Eigen::Matrix2Xd>& slack_W, const Eigen::Vector3d& normal_W);

}  // namespace pushsim::control
