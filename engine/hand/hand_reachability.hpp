#pragma once
// Which wall contact points can a hand reach, now? (thesis Alg. 1, line 1; docs/hand.md,
// "Reachability"). The only place FCL is used: control/ stays Eigen-only and asks through
// this adapter, the way it reads the wall through ControllerContext.
//
// A candidate is reachable by an arm when the palm's straight path from where it is to the
// pre-contact point p_C + standoff n (the last `standoff` is the approach along the wall's
// normal n, which touches the wall by design) stays in the arm's workspace and free of
// collisions: at `path_samples` points along it, the last the pre-contact point itself, the
// arm's inverse kinematics (control/hand/arm_reach, warm-started from the last point) puts the
// palm within tolerance, and the arm so posed touches neither the wall nor the robot's other
// links.
// Collision shapes are the URDF's (boxes, spheres, cylinders, as the physics uses). Pairs of
// the arm and the rest of the robot that already touch in the posture the checker is built
// from (a shoulder inside the chest's box) never count: they are how the model is drawn,
// like adjacent links in a planner's allowed-collision matrix.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "control/hand/arm_reach.hpp"
#include "control/model/model.hpp"
#include "engine/world/world_def.hpp"

namespace pushsim::engine {

struct HandReachDef {
  control::ArmReachDef ik;
  double standoff = 0.08;  // the pre-contact point is this far out of the wall [m]: more
                           // than the hand's own half extent, so that the checked path ends
                           // clear of the wall
  int path_samples = 6;    // points checked along the straight path, the goal included
};

/// @throws std::invalid_argument naming the field.
void validateHandReachDef(const HandReachDef& def);

enum class ReachVerdict {
  Reachable,
  OutOfReach,     // the IK cannot put the palm there, or not along the straight path
  SelfCollision,  // on the way, the arm passes through the robot
  WallCollision,  // on the way, the arm passes through the wall
};

const char* toString(ReachVerdict verdict);

struct CandidateReach {
  ReachVerdict verdict = ReachVerdict::OutOfReach;
  double distance = 0.0;  // the palm's straight travel to the pre-contact point [m]
  double residual = 0.0;  // the IK's distance from its target (the goal, or the path point
                          // it stalled at) [m]
  bool goal_reachable = false;  // the IK gets to the pre-contact point (the path may not)
  Eigen::VectorXd q_goal; // the configuration with the arm at the pre-contact point
};

/// The checker of one arm. Holds FCL objects for the robot's collision shapes and the wall.
class HandReachability {
 public:
  /// @param q_rest a posture whose touching arm-robot pairs are allowed (the scenario's).
  /// @throws std::invalid_argument on a mesh collision shape, a bad def or a bad arm.
  HandReachability(const control::Model& model, const WallDef& wall, control::ArmChain arm,
                   const HandReachDef& def, const Eigen::VectorXd& q_rest);
  ~HandReachability();
  HandReachability(HandReachability&&) noexcept;
  HandReachability& operator=(HandReachability&&) noexcept;

  /// One candidate from configuration q. Allocates (an MPC-period query).
  CandidateReach check(const Eigen::VectorXd& q, const ContactPointDef& contact);

  /// Is the robot posed at q, with its arm's links, in collision with the wall or with itself
  /// (the allowed pairs excepted)? For tests and for the path check.
  ReachVerdict collides(const Eigen::VectorXd& q);

  const control::ArmChain& arm() const;
  int allowedPairs() const;  // how many arm-robot pairs the rest posture allowed

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pushsim::engine
