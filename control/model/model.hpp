#pragma once
// The immutable kinematic tree of a floating-base robot, built once from a URDF.
//
// Conventions (the one place they are written down; every algorithm follows them):
// - World frame W: z up, x forward, y left. Gravity is Model::gravity_W, default
//   (0, 0, -9.81) m/s^2.
// - Body 0 is the floating base B (the URDF root link). Every other body is the child of
//   one revolute joint. Fixed joints do not make bodies: their child links are merged
//   into the parent body (inertia) and kept as Frames.
// - Bodies, and therefore joints, are in the URDF's depth-first order, children visited in
//   the order their joints appear in the file. Body i > 0 carries actuated joint i - 1.
// - Generalized coordinates q (size nq = 7 + nj):
//     q[0:3]  p_WB, position of the base origin in W [m]
//     q[3:7]  quat_WB as (x, y, z, w), Eigen's coeffs() order, unit norm
//     q[7:]   joint angles [rad], joint j at q[7 + j]
// - Generalized velocities v (size nv = 6 + nj):
//     v[0:3]  v_B, linear velocity of the base origin, expressed in B [m/s]
//     v[3:6]  w_B, angular velocity of the base, expressed in B [rad/s]
//     v[6:]   joint rates [rad/s], joint j at v[6 + j]
//   so p_WB' = R_WB v_B and R_WB' = R_WB [w_B]x. integrate() and difference() on
//   R^3 x SO(3) x R^nj are exact inverses of each other under this convention.
// - Joint torques tau have size nj, in joint order; S = [0_{nj x 6}, I_nj] selects them.
// - Spatial vectors are (linear; angular), matching the order of v.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

namespace pushsim::control {

/// Mass properties of a rigid body, expressed in its body frame.
struct SpatialInertia {
  double mass = 0.0;                               // [kg]
  Eigen::Vector3d p_BCom = Eigen::Vector3d::Zero();  // centre of mass in the body frame [m]
  Eigen::Matrix3d I_Com = Eigen::Matrix3d::Zero();   // rotational inertia about the CoM,
                                                     // body-frame axes [kg m^2]
};

/// Joint limits from the URDF <limit> element.
struct JointLimits {
  double lower = 0.0;     // [rad]
  double upper = 0.0;     // [rad]
  double velocity = 0.0;  // [rad/s]
  double effort = 0.0;    // torque limit [N m]
};

/// A rigid body of the tree: the floating base (index 0) or the child of a revolute joint.
struct Body {
  std::string name;        // URDF link name
  std::string joint_name;  // URDF joint name; empty for the base
  int parent = -1;         // parent body index; -1 for the base
  // pose of this body's joint frame in the parent body frame at zero joint angle; the joint
  // frame is the body frame (URDF convention). Includes offsets of merged fixed joints.
  Eigen::Isometry3d X_PB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();  // unit revolute axis in the body frame
  JointLimits limits;      // unused for the base
  SpatialInertia inertia;  // own mass plus every fixed-attached link
  int idx_q = 0;           // first index in q of this body's coordinates
  int idx_v = 0;           // first index in v of this body's coordinates
};

/// A named frame rigidly attached to a body: every URDF link has one (soles, palms, ...).
struct Frame {
  std::string name;
  int body = 0;                                            // body index
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();  // pose in the body frame
};

/// Shape of a visual or collision element.
struct Shape {
  enum class Type { Box, Sphere, Cylinder, Mesh };
  Type type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box full extents [m]; sphere (r,0,0);
                                                   // cylinder (r, length, 0) along z
  std::string mesh_path;                           // absolute path, meshes only
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

/// A visual or collision element attached to a body.
struct Geometry {
  std::string link;  // URDF link it was declared on
  int body = 0;      // body it moves with
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();  // pose in the body frame
  Shape shape;
  Eigen::Vector4d rgba = Eigen::Vector4d(0.8, 0.8, 0.8, 1.0);  // visual colour
};

/// The immutable model. Build it with parseUrdfFile() or parseUrdfString(); never modify
/// it afterwards. Scratch and results live in Data.
struct Model {
  std::string name;
  std::string source;  // file the model was parsed from, for error messages
  std::vector<Body> bodies;
  std::vector<Frame> frames;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  std::vector<std::string> joint_names;  // actuated joints, in joint order (size nj)
  int nq = 7;
  int nv = 6;
  int nj = 0;
  double total_mass = 0.0;  // [kg]
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);  // [m/s^2]

  /// Body index of a URDF link that owns a body, or -1.
  int findBody(std::string_view link_name) const;
  /// Frame index by name, or -1.
  int findFrame(std::string_view frame_name) const;
  /// Joint index (0..nj-1) by name, or -1.
  int findJoint(std::string_view joint_name) const;
  /// Like find*, but @throws std::out_of_range naming the missing entry and the model.
  int bodyIndex(std::string_view link_name) const;
  int frameIndex(std::string_view frame_name) const;
  int jointIndex(std::string_view joint_name) const;

  /// Joint limits as vectors of size nj.
  Eigen::VectorXd effortLimits() const;
  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  /// The joints (0..nj-1) on the path from the base to a frame's body, from the frame
  /// inwards (a leg, for a sole). @throws std::out_of_range on a bad frame index.
  std::vector<int> chainJoints(int frame) const;
};

}  // namespace pushsim::control
