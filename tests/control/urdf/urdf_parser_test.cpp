#include "control/model/urdf_parser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tests/support/temp_dir.hpp"

namespace pushsim::control {
namespace {

using pushsim::testing::sourcePath;

std::string inertial(double m) {
  return "<inertial><origin xyz=\"0 0 0.1\"/><mass value=\"" + std::to_string(m) +
         "\"/><inertia ixx=\"0.02\" iyy=\"0.02\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
}

// a branched tree whose joints are listed in an order that is NOT alphabetical
std::string branchedUrdf() {
  return "<robot name=\"tiny\">"
         "<link name=\"base\">" + inertial(3.0) + "</link>"
         "<link name=\"z_arm\">" + inertial(1.0) + "</link>"
         "<link name=\"a_leg\">" + inertial(2.0) + "</link>"
         "<link name=\"hand\">" + inertial(0.5) + "</link>"
         "<link name=\"tip\"/>"
         "<joint name=\"z_joint\" type=\"revolute\"><parent link=\"base\"/><child link=\"z_arm\"/>"
         "<origin xyz=\"0 0.2 0\"/><axis xyz=\"0 0 2\"/><limit lower=\"-1\" upper=\"1\" effort=\"50\" velocity=\"3\"/></joint>"
         "<joint name=\"a_joint\" type=\"continuous\"><parent link=\"base\"/><child link=\"a_leg\"/>"
         "<origin xyz=\"0 -0.2 0\" rpy=\"0 0 1.5707963267948966\"/><axis xyz=\"1 0 0\"/><limit effort=\"80\" velocity=\"2\"/></joint>"
         "<joint name=\"hand_fixed\" type=\"fixed\"><parent link=\"z_arm\"/><child link=\"hand\"/>"
         "<origin xyz=\"0.3 0 0\"/></joint>"
         "<joint name=\"tip_fixed\" type=\"fixed\"><parent link=\"hand\"/><child link=\"tip\"/>"
         "<origin xyz=\"0.05 0 0\"/></joint>"
         "</robot>";
}

TEST(UrdfParser, BuildsTheTreeInFileOrderWithFixedLinksMerged) {
  const Model m = parseUrdfString(branchedUrdf(), "tiny.urdf");
  ASSERT_EQ(m.nj, 2);
  EXPECT_EQ(m.nq, 9);
  EXPECT_EQ(m.nv, 8);
  EXPECT_EQ(m.joint_names[0], "z_joint");  // file order, not urdfdom's alphabetical order
  EXPECT_EQ(m.joint_names[1], "a_joint");
  EXPECT_EQ(m.bodies[1].name, "z_arm");
  EXPECT_EQ(m.bodies[1].parent, 0);
  EXPECT_EQ(m.bodies[1].idx_q, 7);
  EXPECT_EQ(m.bodies[2].idx_v, 7);
  EXPECT_TRUE(m.bodies[1].axis_B.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(m.bodies[1].limits.effort, 50.0);
  EXPECT_TRUE(std::isinf(m.bodies[2].limits.upper));
  EXPECT_NEAR(m.total_mass, 6.5, 1e-12);

  // the hand is merged into z_arm: mass and CoM by the parallel-axis theorem
  const SpatialInertia& arm = m.bodies[1].inertia;
  EXPECT_NEAR(arm.mass, 1.5, 1e-12);
  EXPECT_TRUE(arm.p_BCom.isApprox(Eigen::Vector3d(0.1, 0.0, 0.1), 1e-12));
  // Iyy about the combined CoM: both own Iyy plus the point-mass terms along x
  EXPECT_NEAR(arm.I_Com(1, 1), 0.04 + 1.0 * 0.01 + 0.5 * 0.04, 1e-12);

  // frames keep the offsets of fixed joints
  const Frame& tip = m.frames[m.frameIndex("tip")];
  EXPECT_EQ(tip.body, 1);
  EXPECT_TRUE(tip.X_BF.translation().isApprox(Eigen::Vector3d(0.35, 0, 0)));
  // the rotated joint origin of a_leg
  EXPECT_NEAR(m.bodies[2].X_PB.linear()(1, 0), 1.0, 1e-12);
}

TEST(UrdfParser, HumanoidHasTheThesisRobotsSize) {
  const Model m = parseUrdfFile(sourcePath("assets/humanoid/humanoid.urdf"));
  EXPECT_EQ(m.nj, 31);
  EXPECT_EQ(m.nv, 37);
  EXPECT_NEAR(m.total_mass, 62.5, 1e-9);
  EXPECT_EQ(m.bodies[0].name, "pelvis");
  EXPECT_EQ(m.joint_names.front(), "l_hip_fe");
  EXPECT_EQ(m.joint_names.back(), "r_wrist_aa");
  for (const char* frame : {"l_sole", "r_sole", "l_palm", "r_palm", "chest", "head"}) {
    EXPECT_GE(m.findFrame(frame), 0) << frame;
  }
  for (int j = 0; j < m.nj; ++j) {
    const JointLimits& lim = m.bodies[j + 1].limits;
    EXPECT_GT(lim.effort, 0.0);
    EXPECT_LT(lim.lower, lim.upper);
  }
  int meshes = 0;
  for (const Geometry& g : m.visuals) meshes += g.shape.type == Shape::Type::Mesh;
  EXPECT_GT(meshes, 10);
  for (const Geometry& g : m.collisions) EXPECT_NE(g.shape.type, Shape::Type::Mesh);
}

std::string errorOf(const std::string& urdf) {
  try {
    parseUrdfString(urdf, "bad.urdf");
  } catch (const UrdfError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << urdf;
  return "";
}

TEST(UrdfParser, ErrorsNameTheFileAndTheElement) {
  EXPECT_NE(errorOf("<robot name=\"r\"><link name=\"a\">").find("bad.urdf: malformed XML"),
            std::string::npos);
  EXPECT_NE(errorOf("<robot name=\"r\">\n<link name=\"a\"></lnk></robot>").find("bad.urdf:2:"),
            std::string::npos);
  EXPECT_NE(errorOf("<robut/>").find("no <robot>"), std::string::npos);

  std::string msg = errorOf(
      "<robot name=\"r\">\n<link name=\"a\">" + inertial(1) + "</link>\n<link name=\"b\">" +
      inertial(1) + "</link>\n<joint name=\"slide\" type=\"prismatic\"><parent link=\"a\"/>"
      "<child link=\"b\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>");
  EXPECT_NE(msg.find("bad.urdf:4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<joint name=\"slide\">"), std::string::npos) << msg;

  msg = errorOf("<robot name=\"r\"><link name=\"a\">" + inertial(1) +
                "</link><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
                "<child link=\"b\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>");
  EXPECT_NE(msg.find("<link name=\"b\">"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no mass"), std::string::npos) << msg;

  msg = errorOf("<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"1\"/>"
                "<inertia ixx=\"1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
                "</link></robot>");
  EXPECT_NE(msg.find("not physical"), std::string::npos) << msg;

  msg = errorOf("<robot name=\"r\"><link name=\"a\">" + inertial(1) +
                "<visual><geometry><mesh filename=\"package://robot/x.stl\"/></geometry></visual></link></robot>");
  EXPECT_NE(msg.find("package://"), std::string::npos) << msg;

  EXPECT_NE(errorOf("<robot name=\"r\"><link name=\"a\">" + inertial(1) +
                    "</link><link name=\"b\">" + inertial(1) +
                    "</link><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
                    "<limit lower=\"0\" upper=\"1\" effort=\"0\" velocity=\"1\"/></joint></robot>")
                .find("effort"),
            std::string::npos);
}

// urdfdom loads an unreadable <inertia> number as 0 and drops an <inertial> whose <mass> it
// cannot read; both are refused at their line (issue 18, found by fuzzing)
TEST(UrdfParser, UnreadableInertialNumbersAreErrorsAtTheirLine) {
  const auto link = [](const std::string& mass, const std::string& ixx) {
    return "<robot name=\"r\">\n<link name=\"pelvis\"><inertial>\n<mass value=\"" + mass + "\"/>\n<inertia ixx=\"" +
           ixx + "\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link></robot>";
  };
  std::string msg = errorOf(link("8", "1e400"));
  EXPECT_NE(msg.find("bad.urdf:4: link 'pelvis': <inertia ixx=\"1e400\">: not a finite number"), std::string::npos)
      << msg;
  msg = errorOf(link("8", "abc"));
  EXPECT_NE(msg.find("<inertia ixx=\"abc\">"), std::string::npos) << msg;
  msg = errorOf(link("8kg", "0.1"));
  EXPECT_NE(msg.find("bad.urdf:3: link 'pelvis': <mass value=\"8kg\">: not a finite number"), std::string::npos)
      << msg;
  EXPECT_NO_THROW(parseUrdfString(link("8", "0.1"), "good.urdf"));
}

// issue 17: package:// URIs resolve through the description's package paths and through
// ROS_PACKAGE_PATH's lists, by package.xml's <name> or the folder's name
TEST(UrdfParser, PackageUrisResolveThroughThePackagePathLists) {
  pushsim::testing::TempDir dir;
  dir.write("share/jvrc_description/package.xml", "<package format=\"3\"><name>my_robot_description</name></package>");
  const std::string mesh = dir.write("share/jvrc_description/meshes/part.stl", "solid s\nendsolid s\n");
  dir.write("other/plain_pkg/meshes/part.stl", "solid s\nendsolid s\n");
  const std::string urdf = "<robot name=\"r\"><link name=\"a\">" + inertial(1) +
                           "<visual><geometry><mesh filename=\"package://my_robot_description/meshes/part.stl\"/>"
                           "</geometry></visual></link></robot>";
  const std::string share = (dir.path() / "share").string();
  const std::string package = (dir.path() / "share" / "jvrc_description").string();
  // the package itself, or the folder holding it, in the description's list
  for (const std::string& d : {share, package}) {
    UrdfOptions options;
    options.packages = {{"robot.yaml package_paths", {d}}};
    const Model m = parseUrdfString(urdf, "r.urdf", dir.path().string(), options);
    ASSERT_EQ(m.visuals.size(), 1u);
    EXPECT_EQ(m.visuals[0].shape.mesh_path, std::filesystem::path(mesh).lexically_normal().string()) << d;
  }
  // in ROS_PACKAGE_PATH (':'-separated), after an empty description list
  UrdfOptions options;
  options.packages = {{"robot.yaml package_paths", {}},
                      rosPackagePath(("/nonexistent::" + share).c_str())};
  EXPECT_EQ(options.packages[1].dirs.size(), 2u);
  EXPECT_EQ(parseUrdfString(urdf, "r.urdf", ".", options).visuals[0].shape.mesh_path,
            std::filesystem::path(mesh).lexically_normal().string());
  // a folder without package.xml is the package of its name
  const std::string plain = "<robot name=\"r\"><link name=\"a\">" + inertial(1) +
                            "<visual><geometry><mesh filename=\"package://plain_pkg/meshes/part.stl\"/>"
                            "</geometry></visual></link></robot>";
  options.packages = {{"robot.yaml package_paths", {(dir.path() / "other").string()}}};
  EXPECT_NO_THROW(parseUrdfString(plain, "r.urdf", ".", options));
}

TEST(UrdfParser, UnknownPackageNamesBothListsAndTheLink) {
  const std::string urdf = "<robot name=\"r\">\n<link name=\"a\">" + inertial(1) +
                           "<visual><geometry><mesh filename=\"package://nowhere/x.stl\"/></geometry></visual>"
                           "</link></robot>";
  UrdfOptions options;
  options.packages = {{"assets/x/robot.yaml package_paths", {"/tmp/a_folder"}}, rosPackagePath(nullptr)};
  try {
    parseUrdfString(urdf, "r.urdf", ".", options);
    FAIL() << "no error";
  } catch (const UrdfError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("r.urdf:2: <link name=\"a\">: mesh 'package://nowhere/x.stl': package 'nowhere' is not in"),
              std::string::npos) << msg;
    EXPECT_NE(msg.find("assets/x/robot.yaml package_paths (/tmp/a_folder)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ROS_PACKAGE_PATH (empty or unset)"), std::string::npos) << msg;
  }
}

// issue 17: the fingers of a robot are locked at 0 rad, their links merged into the hand
TEST(UrdfParser, LockedJointsBecomeFixedAndMergeTheirLinks) {
  const Model full = parseUrdfString(branchedUrdf(), "tiny.urdf");
  UrdfOptions options;
  options.locked_joints = {"z_*"};
  const Model locked = parseUrdfString(branchedUrdf(), "tiny.urdf", ".", options);
  EXPECT_EQ(locked.nj, full.nj - 1);
  EXPECT_EQ(locked.findJoint("z_joint"), -1);
  EXPECT_GE(locked.findJoint("a_joint"), 0);
  EXPECT_NEAR(locked.total_mass, full.total_mass, 1e-12);
  // the locked arm and its hand are part of the base now: the hand frame sits on body 0
  EXPECT_EQ(locked.frames[locked.frameIndex("hand")].body, 0);
  options.locked_joints = {"hand_fixed"};
  EXPECT_THROW(parseUrdfString(branchedUrdf(), "tiny.urdf", ".", options), UrdfError);
  options.locked_joints = {"no_such_*"};
  try {
    parseUrdfString(branchedUrdf(), "tiny.urdf", ".", options);
    FAIL() << "no error";
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot lock 'no_such_*': it matches no revolute"), std::string::npos) << e.what();
  }
}

TEST(UrdfParser, UnreadableFileIsAnError) {
  EXPECT_THROW(parseUrdfFile("/nonexistent/robot.urdf"), UrdfError);
}

TEST(UrdfParser, LookupsThrowWithTheMissingName) {
  const Model m = parseUrdfString(branchedUrdf(), "tiny.urdf");
  EXPECT_EQ(m.findJoint("nope"), -1);
  try {
    m.jointIndex("nope");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos);
  }
}

}  // namespace
}  // namespace pushsim::control
