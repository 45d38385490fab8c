#pragma once
// Trees the control/model tests (and bench/model) run on:
// - "arm": a tiny branched arm on a floating base, not a humanoid: axes off the coordinate
//   axes, rotated joint origins, non-diagonal inertias with offset and rotated inertial
//   frames, fixed links merged into their parents, and a massless frame link;
// - "generated": a 37-dof tree shaped like the humanoid (legs 6+6, waist 3, arms 7+7,
//   neck 2), generated here so that nothing waits for the real asset;
// - "humanoid": assets/humanoid/humanoid.urdf (a missing file fails the test loudly).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "control/model/configuration.hpp"
#include "control/model/contact.hpp"
#include "control/model/model.hpp"
#include "control/model/urdf_parser.hpp"

namespace pushsim::control::testing {

inline std::string branchedArmUrdf() {
  return R"(<?xml version="1.0"?>
<robot name="branched_arm">
  <link name="hub">
    <inertial>
      <origin xyz="0.02 -0.01 0.03" rpy="0.1 0.2 -0.3"/>
      <mass value="3.0"/>
      <inertia ixx="0.05" ixy="0.004" ixz="-0.003" iyy="0.04" iyz="0.002" izz="0.06"/>
    </inertial>
  </link>
  <link name="a1">
    <inertial>
      <origin xyz="0.15 0.01 -0.02" rpy="0.3 0.0 0.4"/>
      <mass value="1.2"/>
      <inertia ixx="0.004" ixy="0.0006" ixz="0.0002" iyy="0.012" iyz="-0.0004" izz="0.011"/>
    </inertial>
  </link>
  <link name="a2">
    <inertial>
      <origin xyz="0.12 -0.02 0.01" rpy="0 0.5 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="-0.0003" ixz="0.0001" iyy="0.006" iyz="0.0002" izz="0.0055"/>
    </inertial>
  </link>
  <link name="a2_tip">
    <inertial>
      <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0.00005" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <link name="b2">
    <inertial>
      <origin xyz="0.0 -0.1 0.03" rpy="-0.2 0.1 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.003" ixy="0.0002" ixz="-0.0001" iyy="0.001" iyz="0.0003" izz="0.0032"/>
    </inertial>
  </link>
  <link name="b2_pad"/>
  <link name="c1">
    <inertial>
      <origin xyz="-0.05 0.02 -0.12" rpy="0 0 0.7"/>
      <mass value="1.5"/>
      <inertia ixx="0.009" ixy="0.001" ixz="0.0007" iyy="0.0095" iyz="-0.0005" izz="0.004"/>
    </inertial>
  </link>
  <link name="c1_foot"/>
  <joint name="j_a1" type="revolute">
    <parent link="hub"/><child link="a1"/>
    <origin xyz="0.1 0.05 -0.02" rpy="0.3 -0.2 0.5"/>
    <axis xyz="0.2 0.9 0.4"/>
    <limit lower="-2.5" upper="2.5" effort="80" velocity="8"/>
  </joint>
  <joint name="j_a2" type="revolute">
    <parent link="a1"/><child link="a2"/>
    <origin xyz="0.3 0.02 0.01" rpy="0 0.4 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="40" velocity="8"/>
  </joint>
  <joint name="j_tip" type="fixed">
    <parent link="a2"/><child link="a2_tip"/>
    <origin xyz="0.25 0.05 0.03" rpy="0.2 0.1 -0.1"/>
  </joint>
  <joint name="j_b2" type="revolute">
    <parent link="a1"/><child link="b2"/>
    <origin xyz="0.1 -0.2 0.05" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="40" velocity="8"/>
  </joint>
  <joint name="j_pad" type="fixed">
    <parent link="b2"/><child link="b2_pad"/>
    <origin xyz="0.0 -0.2 0.0" rpy="0 0 0"/>
  </joint>
  <joint name="j_c1" type="continuous">
    <parent link="hub"/><child link="c1"/>
    <origin xyz="-0.1 0.0 -0.15" rpy="-0.4 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit effort="60" velocity="8"/>
  </joint>
  <joint name="j_foot" type="fixed">
    <parent link="c1"/><child link="c1_foot"/>
    <origin xyz="0.0 0.0 -0.3" rpy="0.1 -0.1 0"/>
  </joint>
</robot>
)";
}

/// A humanoid-shaped tree with 31 revolute joints (nv = 37) and the frame names of the real
/// humanoid: l_sole, r_sole, l_palm, r_palm, chest, head.
inline std::string generatedHumanoidUrdf() {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"generated_humanoid\">\n";
  int salt = 0;
  // every link gets a slightly non-diagonal inertia and an offset CoM
  auto link = [&](const std::string& name, double mass, const Eigen::Vector3d& com,
                  const Eigen::Vector3d& moments) {
    ++salt;
    const double off = 0.02 * moments.minCoeff() * ((salt % 3) - 1.0);
    out << "  <link name=\"" << name << "\"><inertial><origin xyz=\"" << com.x() << " " << com.y()
        << " " << com.z() << "\" rpy=\"0 0 0\"/><mass value=\"" << mass << "\"/><inertia ixx=\""
        << moments.x() << "\" ixy=\"" << off << "\" ixz=\"" << 0.5 * off << "\" iyy=\""
        << moments.y() << "\" iyz=\"" << -off << "\" izz=\"" << moments.z()
        << "\"/></inertial></link>\n";
  };
  auto frame_link = [&](const std::string& name) { out << "  <link name=\"" << name << "\"/>\n"; };
  auto joint = [&](const std::string& name, const std::string& type, const std::string& parent,
                   const std::string& child, const Eigen::Vector3d& xyz, const std::string& axis) {
    out << "  <joint name=\"" << name << "\" type=\"" << type << "\"><parent link=\"" << parent
        << "\"/><child link=\"" << child << "\"/><origin xyz=\"" << xyz.x() << " " << xyz.y() << " "
        << xyz.z() << "\" rpy=\"0 0 0\"/>";
    if (type != "fixed") {
      out << "<axis xyz=\"" << axis << "\"/><limit lower=\"-2.5\" upper=\"2.5\" effort=\"200\" "
                                        "velocity=\"10\"/>";
    }
    out << "</joint>\n";
  };
  link("pelvis", 8.0, {0.0, 0.0, 0.05}, {0.08, 0.06, 0.07});
  for (const std::string side : {"l", "r"}) {
    const double s = side == "l" ? 1.0 : -1.0;
    const std::string p = side + "_";
    link(p + "hip_yaw_link", 1.0, {0, 0, -0.03}, {0.002, 0.002, 0.001});
    link(p + "hip_roll_link", 1.2, {0, 0, -0.02}, {0.002, 0.002, 0.0015});
    link(p + "thigh", 4.0, {0.01, 0, -0.2}, {0.05, 0.05, 0.008});
    link(p + "shin", 3.0, {0.0, 0.0, -0.2}, {0.035, 0.035, 0.005});
    link(p + "ankle_link", 0.5, {0, 0, 0}, {0.0005, 0.0005, 0.0005});
    link(p + "foot", 1.2, {0.03, 0, -0.04}, {0.002, 0.006, 0.007});
    frame_link(p + "sole");
    joint(p + "hip_yaw", "revolute", "pelvis", p + "hip_yaw_link", {0.0, s * 0.1, -0.05}, "0 0 1");
    joint(p + "hip_roll", "revolute", p + "hip_yaw_link", p + "hip_roll_link", {0, 0, -0.06}, "1 0 0");
    joint(p + "hip_pitch", "revolute", p + "hip_roll_link", p + "thigh", {0, 0, -0.04}, "0 1 0");
    joint(p + "knee", "revolute", p + "thigh", p + "shin", {0, 0, -0.42}, "0 1 0");
    joint(p + "ankle_pitch", "revolute", p + "shin", p + "ankle_link", {0, 0, -0.41}, "0 1 0");
    joint(p + "ankle_roll", "revolute", p + "ankle_link", p + "foot", {0, 0, 0}, "1 0 0");
    joint(p + "sole_joint", "fixed", p + "foot", p + "sole", {0.03, 0, -0.08}, "");
  }
  link("waist_yaw_link", 1.0, {0, 0, 0.03}, {0.002, 0.002, 0.002});
  link("waist_pitch_link", 1.0, {0, 0, 0.02}, {0.002, 0.002, 0.002});
  link("torso", 15.0, {0.0, 0.0, 0.2}, {0.3, 0.25, 0.15});
  frame_link("chest");
  joint("waist_yaw", "revolute", "pelvis", "waist_yaw_link", {0, 0, 0.1}, "0 0 1");
  joint("waist_pitch", "revolute", "waist_yaw_link", "waist_pitch_link", {0, 0, 0.05}, "0 1 0");
  joint("waist_roll", "revolute", "waist_pitch_link", "torso", {0, 0, 0.05}, "1 0 0");
  joint("chest_joint", "fixed", "torso", "chest", {0.05, 0, 0.3}, "");
  for (const std::string side : {"l", "r"}) {
    const double s = side == "l" ? 1.0 : -1.0;
    const std::string p = side + "_";
    link(p + "shoulder_pitch_link", 0.8, {0, s * 0.03, 0}, {0.001, 0.001, 0.001});
    link(p + "shoulder_roll_link", 0.8, {0, 0, -0.03}, {0.001, 0.001, 0.001});
    link(p + "upper_arm", 2.0, {0, 0, -0.12}, {0.015, 0.015, 0.002});
    link(p + "forearm", 1.2, {0, 0, -0.1}, {0.008, 0.008, 0.001});
    link(p + "wrist_yaw_link", 0.3, {0, 0, -0.02}, {0.0003, 0.0003, 0.0002});
    link(p + "wrist_pitch_link", 0.3, {0, 0, 0}, {0.0003, 0.0003, 0.0002});
    link(p + "hand", 0.5, {0, 0, -0.06}, {0.001, 0.001, 0.0005});
    frame_link(p + "palm");
    joint(p + "shoulder_pitch", "revolute", "torso", p + "shoulder_pitch_link", {0, s * 0.2, 0.35}, "0 1 0");
    joint(p + "shoulder_roll", "revolute", p + "shoulder_pitch_link", p + "shoulder_roll_link", {0, s * 0.05, 0}, "1 0 0");
    joint(p + "shoulder_yaw", "revolute", p + "shoulder_roll_link", p + "upper_arm", {0, 0, -0.05}, "0 0 1");
    joint(p + "elbow", "revolute", p + "upper_arm", p + "forearm", {0, 0, -0.25}, "0 1 0");
    joint(p + "wrist_yaw", "revolute", p + "forearm", p + "wrist_yaw_link", {0, 0, -0.22}, "0 0 1");
    joint(p + "wrist_pitch", "revolute", p + "wrist_yaw_link", p + "wrist_pitch_link", {0, 0, -0.03}, "0 1 0");
    joint(p + "wrist_roll", "revolute", p + "wrist_pitch_link", p + "hand", {0, 0, -0.02}, "1 0 0");
    joint(p + "palm_joint", "fixed", p + "hand", p + "palm", {0, 0, -0.08}, "");
  }
  link("neck_link", 0.5, {0, 0, 0.03}, {0.0005, 0.0005, 0.0005});
  link("head_link", 3.0, {0.02, 0, 0.1}, {0.015, 0.015, 0.012});
  frame_link("head");
  joint("neck_yaw", "revolute", "torso", "neck_link", {0, 0, 0.45}, "0 0 1");
  joint("neck_pitch", "revolute", "neck_link", "head_link", {0, 0, 0.05}, "0 1 0");
  joint("head_joint", "fixed", "head_link", "head", {0, 0, 0.12}, "");
  out << "</robot>\n";
  return out.str();
}

inline std::string humanoidUrdfPath() { return PUSHSIM_SOURCE_DIR "/assets/humanoid/humanoid.urdf"; }

/// A tree to test on, with the contact frames that make sense for it.
struct TreeCase {
  std::string name;
  Model model;
  std::vector<std::string> frames;         // frames whose kinematics to check
  std::vector<ContactDef> support;         // two contacts with m <= nv (double support)
  std::vector<ContactDef> mixed;           // a flat and a point contact
  std::vector<ContactDef> redundant;       // a point contact on a flat contact's body
};

inline TreeCase armCase() {
  TreeCase c;
  c.name = "arm";
  c.model = parseUrdfString(branchedArmUrdf(), "branched_arm.urdf");
  c.frames = {"hub", "a2_tip", "b2_pad", "c1_foot", "a1"};
  // two flat contacts would be 12 rows for 10 dofs: over-constrained
  c.support = {{"a2_tip", ContactType::Point}, {"c1_foot", ContactType::Flat}};
  c.mixed = {{"b2_pad", ContactType::Flat}, {"c1_foot", ContactType::Point}};
  c.redundant = {{"a2_tip", ContactType::Flat}, {"a2", ContactType::Point}};
  return c;
}

inline TreeCase humanoidLikeCase(Model model, std::string name) {
  TreeCase c;
  c.name = std::move(name);
  c.model = std::move(model);
  c.frames = {"l_sole", "r_sole", "l_palm", "r_palm", "chest", "head"};
  c.support = {{"l_sole", ContactType::Flat}, {"r_sole", ContactType::Flat}};
  c.mixed = {{"l_sole", ContactType::Flat}, {"r_palm", ContactType::Point}};
  c.redundant = {{"l_sole", ContactType::Flat}, {"l_foot", ContactType::Point}};
  return c;
}

inline TreeCase generatedCase() {
  return humanoidLikeCase(parseUrdfString(generatedHumanoidUrdf(), "generated_humanoid.urdf"),
                          "generated");
}

inline TreeCase humanoidCase() { return humanoidLikeCase(parseUrdfFile(humanoidUrdfPath()), "humanoid"); }

/// Random unit quaternion, position in a box of half-width `reach` [m], joints in
/// [-1.2, 1.2] rad.
inline Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng, double reach = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q(model.nq);
  for (int i = 0; i < 3; ++i) q[i] = reach * u(rng);
  Eigen::Vector4d quat;
  for (int i = 0; i < 4; ++i) quat[i] = u(rng);
  q.segment<4>(3) = quat.normalized();
  for (int j = 0; j < model.nj; ++j) q[7 + j] = 1.2 * u(rng);
  return q;
}

inline Eigen::VectorXd randomVector(int n, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

/// The configuration reached from q after time t at the constant velocity v (qdd = 0): the
/// base follows X_WB(t) = X_WB(0) exp(t [v_B, w_B]^) on SE(3). Computed with Eigen's matrix
/// exponential, independently of control/model's Lie group code.
inline Eigen::VectorXd flowConstantVelocity(const Model& model, const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& v, double t) {
  Eigen::Matrix4d twist = Eigen::Matrix4d::Zero();
  const Eigen::Vector3d w = v.segment<3>(3);
  twist.topLeftCorner<3, 3>() << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  twist.topRightCorner<3, 1>() = v.head<3>();
  const Eigen::Matrix4d step = (twist * t).exp();
  Eigen::Matrix4d X0 = Eigen::Matrix4d::Identity();
  const Eigen::Quaterniond quat0(q[6], q[3], q[4], q[5]);
  X0.topLeftCorner<3, 3>() = quat0.toRotationMatrix();
  X0.topRightCorner<3, 1>() = q.head<3>();
  const Eigen::Matrix4d X1 = X0 * step;
  Eigen::VectorXd out = q;
  out.head<3>() = X1.topRightCorner<3, 1>();
  Eigen::Quaterniond quat1(Eigen::Matrix3d(X1.topLeftCorner<3, 3>()));
  if (quat1.dot(quat0) < 0.0) quat1.coeffs() *= -1.0;
  out.segment<4>(3) = quat1.normalized().coeffs();
  out.tail(model.nj) = q.tail(model.nj) + t * v.tail(model.nj);
  return out;
}

/// Rotation vector of R1 R0^T (world-axes angular displacement), via Eigen's AngleAxis.
inline Eigen::Vector3d rotationDifferenceWorld(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1) {
  const Eigen::AngleAxisd aa(R1 * R0.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace pushsim::control::testing

namespace pushsim::control::testing {

/// The tree named by a test parameter: "arm", "generated" or "humanoid".
inline TreeCase loadCase(const std::string& name) {
  if (name == "arm") return armCase();
  if (name == "generated") return generatedCase();
  return humanoidCase();
}

}  // namespace pushsim::control::testing

