#pragma once
// A robot description (robot.yaml, beside the URDF): what pushsim needs to know about a robot
// that its URDF does not say. Every key is optional; without the file, or for a key it
// leaves out, the defaults are our humanoid's (assets/humanoid/robot.yaml spells them out).
//   package_paths: [<dir>, ...]      # where package:// URIs look, relative to this file;
//                                    # ROS_PACKAGE_PATH is searched after them
//   postures: postures.yaml          # the named postures (posture_file.hpp), relative
//   locked_joints: ["*_UTHUMB", ...] # globs of joints built as fixed at 0 rad (fingers)
//   feet:                            # frames at the sole centre, z out of the sole: the
//     left: {frame: l_sole}          # contacts, the CoP, the only links allowed on the ground
//     right: {frame: r_sole}
//     # a frame the URDF lacks is made on a link, at a position in the link frame [m]; a
//     # sole [length, width] [m] adds a 2 cm collision box whose bottom face is the sole
//     # (for a URDF whose foot collisions are meshes):
//     # left: {frame: l_sole, link: L_ANKLE_P_S, position: [0.031, 0, -0.1077], sole: [0.25, 0.1]}
//   ignore_collision_meshes: false   # true: drop the URDF's mesh collision elements, which
//                                    # the physics cannot take (the soles above still collide)
//   hands:                           # the frames that reach for wall contacts: the palm's
//     left: {frame: l_palm}          # contact point, the hand-contact code's only hand name
//     right: {frame: r_palm}
//     # a frame the URDF lacks is made on a link, at the contact point in the link frame [m]:
//     # left: {frame: l_palm, link: L_WRIST_Y_S, position: [0, 0, -0.1]}
//   trunk: chest                     # the frame the arms start from
//   joint_groups:                    # named globs of joints; "@legs" in a per-joint
//     legs: ["*_hip_*", "*_knee", "*_ankle_*"]   # parameter map sets all of them
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "control/model/model.hpp"
#include "control/model/urdf_parser.hpp"

namespace pushsim::engine {

/// A description's joint groups: names and their globs, in file order.
using JointGroups = std::vector<std::pair<std::string, std::vector<std::string>>>;

/// A foot's sole frame, and how to make it when the URDF lacks it.
struct FootDescription {
  std::string frame;
  std::string link;                                       // empty: the URDF has the frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     // in the link frame [m]
  Eigen::Vector2d sole = Eigen::Vector2d::Zero();         // [length, width] [m]; 0: none
};

/// A hand's contact frame (the palm), and how to make it when the URDF lacks it.
struct HandDescription {
  std::string frame;
  std::string link;                                    // empty: the URDF has the frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // the contact point in the link frame [m]
};

struct RobotDescription {
  std::string path;  // the robot.yaml read, or empty when the URDF has none beside it
  std::vector<std::string> package_paths;  // absolute
  std::string postures;                    // absolute path of the postures file
  bool postures_given = false;             // named in the file, not the default
  std::vector<std::string> locked_joints;  // glob patterns
  FootDescription feet[2] = {{"l_sole", "", Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero()},
                             {"r_sole", "", Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero()}};
  bool ignore_collision_meshes = false;
  HandDescription hands[2] = {{"l_palm", "", Eigen::Vector3d::Zero()}, {"r_palm", "", Eigen::Vector3d::Zero()}};
  std::string trunk_frame = "chest";
  JointGroups joint_groups;  // in file order
};

/// Per joint (size model.nj), the name of the first group whose globs match it, or "" for
/// a joint in no group: how code that sorts joints by limb sees them, instead of by name.
std::vector<std::string> jointGroupOf(const JointGroups& groups, const control::Model& model);

/// The description beside `urdf_path` (its folder's robot.yaml), or the defaults when there
/// is none. @throws ScenarioError naming file:line:col and the key.
RobotDescription loadRobotDescription(const std::string& urdf_path);

/// The URDF options of a description: its package paths, then ROS_PACKAGE_PATH (read from
/// the environment here), and its locked joints.
control::UrdfOptions urdfOptions(const RobotDescription& description);

/// The model of the URDF with what the description adds (sole frames and boxes) and drops
/// (collision meshes), its frames and joint groups checked.
/// @throws ScenarioError at the key that names a frame or link the model lacks, or at a
///   joint group pattern that matches no joint.
control::Model applyRobotDescription(const RobotDescription& description, control::Model model);

}  // namespace pushsim::engine
