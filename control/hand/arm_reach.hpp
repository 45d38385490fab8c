#pragma once
// Can a hand get to a point? The arm's own inverse kinematics, position only (thesis Alg. 1
// asks for the reachable contact points every MPC period; docs/hand.md, "Reachability").
//
// The arm is the chain of joints between a trunk frame (the humanoid's "chest") and a hand
// frame ("l_palm"): everything inwards of the trunk (the base, the legs, the waist) holds
// still, so that reaching never moves the balance the MPC plans. The solve is damped least
// squares on the hand's position,
//     dq = J' (J J' + lambda^2 I)^-1 (p* - p),      J: 3 x n_arm, world axes,
// each step clamped to max_step per joint and the joints to their URDF limits (a joint on its
// limit that the step would push further leaves that step's Jacobian). It is deterministic and
// local: it starts from the arm's current angles, as the reach would, and if that stalls, once
// more from the middle of the arm's joint ranges.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

/// One arm: the hand frame and the joints that move it (0..nj-1, from the trunk outwards).
struct ArmChain {
  int hand_frame = -1;
  int trunk_frame = -1;
  std::vector<int> joints;
  std::vector<int> bodies;  // the bodies those joints move (the arm's links), same order
  // no configuration puts the hand farther than this from the first joint's origin: the
  // sum of the link offsets outwards of it (the triangle inequality) [m]
  double length = 0.0;
  Eigen::VectorXd lower, upper;  // the arm joints' URDF limits, same order [rad];
                                 // lower >= upper: none
};

/// @throws std::invalid_argument naming the frame if either is missing, if the hand is not
///   outwards of the trunk, or if no joint lies between them.
ArmChain makeArmChain(const Model& model, const std::string& hand_frame, const std::string& trunk_frame);

struct ArmReachDef {
  int max_iterations = 60;
  double tolerance = 0.01;   // reached: hand within this of the target [m]
  double damping = 0.05;     // lambda of the damped least squares [m]
  double max_step = 0.25;    // per joint and iteration [rad]
  bool restart_mid_range = true;  // a failed solve tries again from the middle of the ranges
  // a solve whose best residual has not dropped by stall_progress in stall_iterations
  // iterations ends there, unreached: stuck solves bounced between two poses or crept at a
  // limit for the rest of max_iterations (stall_iterations > max_iterations: never)
  int stall_iterations = 8;
  double stall_progress = 1e-4;  // [m]
};

/// @throws std::invalid_argument naming the field if a value is not finite and > 0.
void validateArmReachDef(const ArmReachDef& def);

struct ArmReachResult {
  bool reached = false;
  double residual = 0.0;       // |p* - p_hand| at the end [m]
  int iterations = 0;
  Eigen::VectorXd q;           // the whole configuration with the arm at its solution
};

/// The hand of `arm` towards p_WTarget from configuration q (only the arm's joints change).
/// A target beyond arm.length from the shoulder returns at once, unreached. Scratch in `data`.
/// Allocates the result's q (an MPC-period query, not a control tick).
ArmReachResult solveArmReach(const Model& model, Data& data, const ArmChain& arm, const ArmReachDef& def,
                             const Eigen::VectorXd& q, const Eigen::Vector3d& p_WTarget);

/// The same solve, bit for bit, for a caller that keeps `data` posed instead of paying for the
/// whole tree's forward kinematics on every call (a reach check solves six per candidate).
/// @pre data holds forwardKinematics of a configuration that agrees with q on every joint
///   inwards of the arm (the arm's own angles may differ). On return the arm's bodies in data
///   are posed at the result's q (the bits of the tree's pass there) and the rest is untouched,
///   so the precondition still holds.
ArmReachResult solveArmReachPosed(const Model& model, Data& data, const ArmChain& arm, const ArmReachDef& def,
                                  const Eigen::VectorXd& q, const Eigen::Vector3d& p_WTarget);

/// Is p_W within the arm's length (plus the tolerance) of its shoulder, the first joint's origin?
/// Farther, no solve can reach it. @pre data posed inwards of the arm (the arm's own bodies
/// may be posed anywhere).
bool withinArmLength(const Model& model, const Data& data, const ArmChain& arm, const ArmReachDef& def,
                     const Eigen::Vector3d& p_W);

}  // namespace pushsim::control
