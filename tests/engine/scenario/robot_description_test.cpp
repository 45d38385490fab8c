// Robot descriptions (robot.yaml beside the URDF, issue 17): the frames and files a robot
// names for itself, and the errors that point at its keys.
#include "engine/scenario/robot_description.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "control/model/urdf_parser.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// a copy of the test biped (tests/data/biped5) with this robot.yaml, or none if empty
std::string bipedCopy(const TempDir& dir, const std::string& robot_yaml) {
  const std::string urdf = dir.write("biped/biped5.urdf", readText(sourcePath("tests/data/biped5/biped5.urdf")));
  dir.write("biped/postures.yaml", readText(sourcePath("tests/data/biped5/postures.yaml")));
  if (!robot_yaml.empty()) dir.write("biped/robot.yaml", robot_yaml);
  return urdf;
}

std::string errorOf(const std::string& scenario) {
  try {
    loadScenario(scenario);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotDescription, OurHumanoidsFileSpellsOutTheDefaults) {
  const RobotDescription d = loadRobotDescription(sourcePath("assets/humanoid/humanoid.urdf"));
  EXPECT_EQ(d.path, sourcePath("assets/humanoid/robot.yaml"));
  const RobotDescription defaults;
  EXPECT_EQ(d.feet[0].frame, defaults.feet[0].frame);
  EXPECT_EQ(d.feet[1].frame, defaults.feet[1].frame);
  EXPECT_TRUE(d.feet[0].link.empty());
  EXPECT_FALSE(d.ignore_collision_meshes);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(d.hands[i].frame, defaults.hands[i].frame);
    EXPECT_EQ(d.hands[i].link, defaults.hands[i].link);
  }
  EXPECT_EQ(d.trunk_frame, defaults.trunk_frame);
  EXPECT_EQ(d.postures, sourcePath("assets/humanoid/postures.yaml"));
  EXPECT_TRUE(d.locked_joints.empty());
  ASSERT_EQ(d.joint_groups.size(), 3u);
  EXPECT_EQ(d.joint_groups[0].first, "legs");
}

TEST(RobotDescription, SoleFramesComeFromTheDescription) {
  TempDir dir;
  const std::string urdf = bipedCopy(dir, readText(sourcePath("tests/data/biped5/robot.yaml")));
  const std::string yaml = dir.write("s.yaml", "robot:\n  urdf: " + urdf + "\n");
  const Scenario s = loadScenario(yaml);
  EXPECT_EQ(s.world.left_sole_frame, "left_sole");
  EXPECT_EQ(s.world.right_sole_frame, "right_sole");
  EXPECT_EQ(s.world.trunk_frame, "pelvis");
  EXPECT_EQ(s.robot_description, (dir.path() / "biped" / "robot.yaml").string());
  EXPECT_EQ(s.model->nj, 10);
  // the description is an input of the run: changing it changes the scenario's hash
  const std::uint64_t hash = s.hash;
  dir.write("biped/robot.yaml", readText(sourcePath("tests/data/biped5/robot.yaml")) + "# changed\n");
  EXPECT_NE(loadScenario(yaml).hash, hash);
}

TEST(RobotDescription, ErrorsNameTheFileTheLineAndTheKey) {
  TempDir dir;
  std::string urdf = bipedCopy(dir, "feet:\n  left: {frame: left_sole}\n  right: {frame: r_foot}\n");
  const std::string yaml = dir.write("s.yaml", "robot:\n  urdf: " + urdf + "\n");
  std::string msg = errorOf(yaml);
  EXPECT_NE(msg.find("robot.yaml:3:18: feet.right.frame: the robot has no frame 'r_foot'"), std::string::npos) << msg;

  dir.write("biped/robot.yaml", "feet:\n  left: {name: left_sole}\n");
  msg = errorOf(yaml);
  EXPECT_NE(msg.find("robot.yaml:2:10: feet.left.name: unknown key (allowed here: frame, link, position, sole)"),
            std::string::npos) << msg;

  // a sole frame made on a link that does not exist, and one that exists already
  dir.write("biped/robot.yaml", "feet:\n  left: {frame: l_sole, link: left_toe, position: [0, 0, 0]}\n");
  msg = errorOf(yaml);
  EXPECT_NE(msg.find("robot.yaml:2:31: feet.left.link: the robot has no link 'left_toe'"), std::string::npos) << msg;
  dir.write("biped/robot.yaml", "feet:\n  left: {frame: left_sole, link: left_foot, sole: [0.2, 0]}\n");
  msg = errorOf(yaml);
  EXPECT_NE(msg.find("feet.left.sole: expected [length, width] in (0, 1) m"), std::string::npos) << msg;

  dir.write("biped/robot.yaml", "package_paths: [no_such_folder]\n");
  msg = errorOf(yaml);
  EXPECT_NE(msg.find("robot.yaml:1:17: package_paths[0]: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("is not a folder"), std::string::npos) << msg;

  dir.write("biped/robot.yaml", "locked_joints: [\"*_finger\"]\n");
  msg = errorOf(yaml);
  EXPECT_NE(msg.find("cannot lock '*_finger'"), std::string::npos) << msg;

  dir.write("biped/robot.yaml", "postures: stances.yaml\n");
  msg = errorOf(yaml);
  EXPECT_NE(msg.find("robot.yaml:1:11: postures: the postures file"), std::string::npos) << msg;
}

// a sole frame the URDF lacks, made on the foot link, and a sole box under it: the biped's
// own left_sole sits at (0.03, 0, -0.05) in left_foot, so the made frame must coincide with it
TEST(RobotDescription, MakesASoleFrameAndItsBoxOnALink) {
  TempDir dir;
  const std::string urdf = bipedCopy(dir,
      "postures: postures.yaml\nignore_collision_meshes: true\nfeet:\n"
      "  left: {frame: l_made, link: left_foot, position: [0.03, 0.0, -0.05], sole: [0.2, 0.08]}\n"
      "  right: {frame: right_sole}\n");
  const Scenario s = loadScenario(dir.write("s.yaml", "robot:\n  urdf: " + urdf + "\n"));
  const control::Model& m = *s.model;
  EXPECT_EQ(s.world.left_sole_frame, "l_made");
  const control::Frame& made = m.frames[m.frameIndex("l_made")];
  const control::Frame& own = m.frames[m.frameIndex("left_sole")];
  EXPECT_EQ(made.body, own.body);
  EXPECT_LT((made.X_BF.matrix() - own.X_BF.matrix()).norm(), 1e-12);
  const control::Model bare = control::parseUrdfFile(urdf);
  ASSERT_EQ(m.collisions.size(), bare.collisions.size() + 1);
  const control::Geometry& box = m.collisions.back();
  EXPECT_EQ(box.body, own.body);
  EXPECT_EQ(box.shape.type, control::Shape::Type::Box);
  EXPECT_LT((box.shape.size - Eigen::Vector3d(0.2, 0.08, 0.02)).norm(), 1e-12);
  // its bottom face is the sole: the box centre 1 cm above the frame
  const Eigen::Vector3d centre_F = made.X_BF.inverse() * box.X_BG.translation();
  EXPECT_LT((centre_F - Eigen::Vector3d(0, 0, 0.01)).norm(), 1e-12);
}

// JVRC-1's URDF alone (no robot.yaml beside it): its package://jvrc_description meshes are
// found through ROS_PACKAGE_PATH (assets/ holds jvrc1/, whose package.xml names the
// package), and without it the error names both places it looked
TEST(RobotDescription, PackageUrisResolveThroughRosPackagePathOrNameBothLists) {
  TempDir dir;
  const std::string urdf = dir.write("jvrc1.urdf", readText(sourcePath("assets/jvrc1/urdf/jvrc1.urdf")));
  const RobotDescription none = loadRobotDescription(urdf);
  ASSERT_TRUE(none.path.empty());
  const char* saved = std::getenv("ROS_PACKAGE_PATH");
  const std::string previous = saved != nullptr ? saved : "";
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + sourcePath("assets")).c_str(), 1);
  const control::Model m = control::parseUrdfFile(urdf, urdfOptions(none));
  ASSERT_FALSE(m.visuals.empty());
  EXPECT_EQ(m.visuals[0].shape.mesh_path.rfind(sourcePath("assets/jvrc1/meshes/"), 0), 0u) << m.visuals[0].shape.mesh_path;
  ::unsetenv("ROS_PACKAGE_PATH");
  std::string msg;
  try {
    control::parseUrdfFile(urdf, urdfOptions(none));
  } catch (const control::UrdfError& e) {
    msg = e.what();
  }
  if (saved != nullptr) ::setenv("ROS_PACKAGE_PATH", previous.c_str(), 1);
  EXPECT_NE(msg.find("package 'jvrc_description' is not in the robot description's package_paths"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ROS_PACKAGE_PATH (empty or unset)"), std::string::npos) << msg;
}

// issue 17 item 1: joint groups name the robot's joints for parameter maps
TEST(RobotDescription, JointGroupsSetPerJointParameters) {
  TempDir dir;
  const std::string urdf = bipedCopy(dir,
      "postures: postures.yaml\nfeet:\n  left: {frame: left_sole}\n  right: {frame: right_sole}\n"
      "joint_groups:\n  knees: [\"*_knee\"]\n  hips: [\"*_hip_*\"]\n");
  const std::string yaml = dir.write("s.yaml", "robot:\n  urdf: " + urdf +
                                                   "\ncontroller:\n  type: pd_posture\n  kp: {\"*\": 100, \"@knees\": 700, \"@hips\": 400}\n");
  const Scenario s = loadScenario(yaml);
  const Eigen::VectorXd& kp = s.controller.params.at("kp");
  for (int j = 0; j < s.model->nj; ++j) {
    const std::string& name = s.model->joint_names[j];
    const double want = name.find("knee") != std::string::npos ? 700.0 : name.find("hip") != std::string::npos ? 400.0 : 100.0;
    EXPECT_EQ(kp[j], want) << name;
  }
  dir.write("s.yaml", "robot:\n  urdf: " + urdf + "\ncontroller:\n  type: pd_posture\n  kp: {\"@legs\": 700}\n");
  std::string msg = errorOf(yaml);
  EXPECT_NE(msg.find("s.yaml:5:17: controller.kp.@legs: the robot has no joint group 'legs' (have: knees, hips)"),
            std::string::npos) << msg;
  dir.write("biped/robot.yaml", "feet:\n  left: {frame: left_sole}\n  right: {frame: right_sole}\n"
                                "joint_groups:\n  toes: [\"*_toe\"]\n");
  msg = errorOf(yaml);
  EXPECT_NE(msg.find("robot.yaml:5:10: joint_groups.toes[0]: matches no joint of the robot"), std::string::npos) << msg;
}

TEST(RobotDescription, MissingPosturesFileSaysWhatItIsAndWhatItHolds) {
  TempDir dir;
  const std::string urdf = dir.write("bare/biped5.urdf", readText(sourcePath("tests/data/biped5/biped5.urdf")));
  const std::string msg = errorOf(dir.write("s.yaml", "robot:\n  urdf: " + urdf + "\n"));
  EXPECT_NE(msg.find("s.yaml:2:9: robot.urdf: the robot has no postures file"), std::string::npos) << msg;
  EXPECT_NE(msg.find("postures.yaml beside the URDF"), std::string::npos) << msg;
  EXPECT_NE(msg.find("support, base_position, base_orientation [w, x, y, z] and joints"), std::string::npos) << msg;
  EXPECT_NE(msg.find("robot.yaml"), std::string::npos) << msg;
}

// a hand's contact point on a link (robot.yaml hands: link and position), the frame the
// hand-contact code reaches with; the biped has no hands, so the points go on its pelvis
TEST(RobotDescription, MakesAHandContactFrameOnALink) {
  TempDir dir;
  const std::string urdf = bipedCopy(dir,
      "postures: postures.yaml\nfeet:\n  left: {frame: left_sole}\n  right: {frame: right_sole}\n"
      "trunk: pelvis\nhands:\n  left: {frame: l_touch, link: pelvis, position: [0.1, 0.2, 0.3]}\n"
      "  right: {frame: right_sole}\n");
  const Scenario s = loadScenario(dir.write("s.yaml", "robot:\n  urdf: " + urdf + "\n"));
  const control::Model& m = *s.model;
  EXPECT_EQ(s.world.left_hand_frame, "l_touch");
  EXPECT_EQ(s.world.right_hand_frame, "right_sole");
  const control::Frame& touch = m.frames[m.frameIndex("l_touch")];
  EXPECT_EQ(touch.body, m.bodyIndex("pelvis"));
  EXPECT_LT((touch.X_BF.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-12);

  dir.write("biped/robot.yaml", "hands:\n  left: {frame: l_touch, position: [0, 0, 0]}\n");
  EXPECT_NE(errorOf(dir.write("s.yaml", "robot:\n  urdf: " + urdf + "\n")).find(
                "robot.yaml:2:36: hands.left.position: a contact point needs the link it is on"),
            std::string::npos)
      << errorOf((dir.path() / "s.yaml").string());
  dir.write("biped/robot.yaml", "feet:\n  left: {frame: left_sole}\n  right: {frame: right_sole}\n"
                                "hands:\n  left: {frame: l_touch, link: no_link, position: [0, 0, 0]}\n");
  EXPECT_NE(errorOf((dir.path() / "s.yaml").string()).find("hands.left.link: the robot has no link 'no_link'"),
            std::string::npos)
      << errorOf((dir.path() / "s.yaml").string());
}

// the joints' groups by the description, first matching group first (the gains command and
// the GUI's heatmap sort rows by them); a joint in no group has ""
TEST(RobotDescription, JointGroupOfNamesEachJointsFirstGroup) {
  const Scenario s = loadScenario(sourcePath("scenarios/jvrc1_stand.yaml"));
  const std::vector<std::string> g = jointGroupOf(s.joint_groups, *s.model);
  ASSERT_EQ(g.size(), 32u);
  EXPECT_EQ(g[static_cast<std::size_t>(s.model->jointIndex("R_KNEE"))], "legs");
  EXPECT_EQ(g[static_cast<std::size_t>(s.model->jointIndex("WAIST_P"))], "torso");
  EXPECT_EQ(g[static_cast<std::size_t>(s.model->jointIndex("NECK_Y"))], "head");
  EXPECT_EQ(g[static_cast<std::size_t>(s.model->jointIndex("L_ELBOW_P"))], "arms");
  const JointGroups overlapping = {{"knees", {"*_KNEE"}}, {"legs", {"*_KNEE", "*_HIP_*"}}};
  const std::vector<std::string> o = jointGroupOf(overlapping, *s.model);
  EXPECT_EQ(o[static_cast<std::size_t>(s.model->jointIndex("L_KNEE"))], "knees");
  EXPECT_EQ(o[static_cast<std::size_t>(s.model->jointIndex("L_HIP_P"))], "legs");
  EXPECT_EQ(o[static_cast<std::size_t>(s.model->jointIndex("NECK_Y"))], "");
}

}  // namespace
}  // namespace pushsim::engine
