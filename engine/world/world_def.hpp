#pragma once
// Plain definitions of the physics world, with defaults; validated by PhysicsWorld.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace pushsim::engine {

/// A candidate hand-contact point on the wall (thesis Fig. 5.1 spheres).
struct ContactPointDef {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();       // position on the wall surface [m]
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitY(); // unit surface normal, out of the wall
  double friction = 1.0;                               // Coulomb coefficient mu [-]
};

/// A box-shaped wall, standing on the ground.
struct WallDef {
  bool enabled = true;
  // centre of the box [m]; default: beside the robot's left side, face at y = 0.6 m
  Eigen::Vector3d p_WCenter = Eigen::Vector3d(0.0, 0.65, 1.0);
  double yaw = 0.0;                                      // rotation about world z [rad]
  Eigen::Vector3d size = Eigen::Vector3d(4.0, 0.1, 2.0);  // full extents: length, thickness,
                                                          // height, in the wall frame [m]
  double friction = 1.0;                                 // [-]
};

struct GroundDef {
  double friction = 1.0;     // Coulomb coefficient [-]
  double restitution = 0.0;  // [-]
};

struct WorldDef {
  double dt = 1e-3;           // physics and control period [s]
  int substeps = 1;           // Bullet steps per period (each of dt / substeps)
  int solver_iterations = 10; // constraint solver iterations per Bullet step
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);  // [m/s^2]
  double collision_margin = 1e-3;  // Bullet collision margin of robot shapes [m]
  // a robot body's ground contacts are re-anchored together when any of them slips, so that
  // their friction anchors never hold internal forces (physics_world.cpp); false: Bullet's
  // own per-point anchors
  bool rigid_friction_anchors = true;
  GroundDef ground;
  WallDef wall;
  std::vector<ContactPointDef> contact_points;
  // the reach check poses the body this far ahead along the wall at its velocity along it, so
  // that a walk passing the wall reaches for where its shoulder will be (docs/hand.md sec. 13);
  // 0: the body where it is [s]
  double contact_reach_lookahead = 0.0;
  // frames whose bodies are the feet: per-foot CoP, and the only bodies allowed on the ground
  std::string left_sole_frame = "l_sole";
  std::string right_sole_frame = "r_sole";
  // the hands that may reach for the contact points, and the trunk their arms start from
  std::string left_hand_frame = "l_palm";
  std::string right_hand_frame = "r_palm";
  std::string trunk_frame = "chest";
};

inline WorldDef defaultWorldDef() { return WorldDef{}; }

}  // namespace pushsim::engine
