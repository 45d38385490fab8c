// control/model against Bullet's own multibody algorithms, on the same URDF: forward
// kinematics, and forward dynamics without and with the feet held by contact forces.
#include <gtest/gtest.h>

#include <random>

#include "control/model/contact.hpp"
#include "control/model/data.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/urdf_parser.hpp"
#include "engine/scenario/robot_description.hpp"
#include "engine/world/physics_world.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim {
namespace {

using pushsim::testing::sourcePath;

// a tree that is not a humanoid: off-axis joint origins, rotated joint frames, full inertias
const char* kArmUrdf = R"(<robot name="arm">
  <link name="base"><inertial><origin xyz="0.01 -0.02 0.03"/><mass value="4"/>
    <inertia ixx="0.05" iyy="0.04" izz="0.03" ixy="0.002" ixz="-0.001" iyz="0.003"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0.1 0.01 0" rpy="0.2 0 0.1"/><mass value="1.5"/>
    <inertia ixx="0.004" iyy="0.02" izz="0.019" ixy="0.001" ixz="0" iyz="0.0005"/></inertial></link>
  <link name="lower"><inertial><origin xyz="0.12 0 0.01"/><mass value="0.8"/>
    <inertia ixx="0.002" iyy="0.01" izz="0.01" ixy="0" ixz="0.0004" iyz="0"/></inertial></link>
  <link name="side"><inertial><origin xyz="0 0.05 0"/><mass value="0.6"/>
    <inertia ixx="0.001" iyy="0.0008" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l_sole"/><link name="r_sole"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0.05 0.02 0.1" rpy="0.3 -0.2 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="lower"/>
    <origin xyz="0.25 0 0" rpy="0 0.4 0"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/></joint>
  <joint name="j3" type="continuous"><parent link="base"/><child link="side"/>
    <origin xyz="0 0.1 -0.05"/><axis xyz="1 0 0"/><limit effort="50" velocity="10"/></joint>
  <joint name="ls" type="fixed"><parent link="lower"/><child link="l_sole"/><origin xyz="0.2 0 0"/></joint>
  <joint name="rs" type="fixed"><parent link="side"/><child link="r_sole"/><origin xyz="0 0.1 0" rpy="0.1 0.2 0.3"/></joint>
</robot>)";

struct Trees : ::testing::TestWithParam<const char*> {
  control::Model load() const {
    const std::string which = GetParam();
    if (which == "humanoid") return control::parseUrdfFile(sourcePath("assets/humanoid/humanoid.urdf"));
    if (which == "jvrc1") {
      // as a scenario loads it: package:// meshes, fingers locked, sole frames and boxes added
      const std::string urdf = sourcePath("assets/jvrc1/urdf/jvrc1.urdf");
      const engine::RobotDescription d = engine::loadRobotDescription(urdf);
      return engine::applyRobotDescription(d, control::parseUrdfFile(urdf, engine::urdfOptions(d)));
    }
    return control::parseUrdfString(kArmUrdf, "arm.urdf");
  }
};

engine::WorldDef freeSpace() {
  engine::WorldDef def;
  def.wall.enabled = false;
  return def;
}

void randomState(const control::Model& m, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.resize(m.nq);
  v.resize(m.nv);
  for (int i = 0; i < m.nq; ++i) q[i] = u(rng);
  q.segment<4>(3).normalize();
  q[2] += 3.0;  // well above the ground: no contacts
  for (int i = 0; i < m.nv; ++i) v[i] = 2.0 * u(rng);
}

double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

TEST_P(Trees, ForwardKinematicsMatchesBulletsLinkPoses) {
  const control::Model m = load();
  control::Data data(m);
  engine::PhysicsWorld world(m, freeSpace());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q, v;
    randomState(m, rng, q, v);
    world.setState(q, v);
    control::forwardKinematics(m, data, q);
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      const Eigen::Isometry3d X_bullet = world.bodyPose(static_cast<int>(b));
      EXPECT_LT((X_bullet.matrix() - data.X_WB[b].matrix()).cwiseAbs().maxCoeff(), 1e-12)
          << m.bodies[b].name;
    }
    EXPECT_LT((world.centerOfMass() - control::centerOfMass(m, data, q)).norm(), 1e-12);
  }
}

TEST_P(Trees, ForwardDynamicsMatchesBulletWithoutContacts) {
  const control::Model m = load();
  control::Data data(m);
  engine::PhysicsWorld world(m, freeSpace());
  std::mt19937 rng(5);
  std::normal_distribution<double> torque(0.0, 10.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, v, tau(m.nj);
    randomState(m, rng, q, v);
    for (int j = 0; j < m.nj; ++j) tau[j] = torque(rng);
    ASSERT_TRUE(control::forwardDynamics(m, data, q, v, tau));
    const Eigen::VectorXd qdd_bullet = world.bulletForwardDynamics(q, v, tau);
    EXPECT_LT(relativeError(data.qdd, qdd_bullet), 1e-8) << "trial " << trial;
  }
}

// feet held in place: our constrained qdd and contact wrenches, given to Bullet as external
// wrenches on the feet, must give Bullet's unconstrained qdd
TEST_P(Trees, ContactDynamicsMatchesBulletWithTheFeetHeld) {
  const control::Model m = load();
  control::Data data(m);
  const control::ContactSet set = control::makeContactSet(
      m, {{"l_sole", control::ContactType::Flat}, {"r_sole", control::ContactType::Point}});
  control::ContactData cdata(m, set);
  engine::PhysicsWorld world(m, freeSpace());
  std::mt19937 rng(11);
  std::normal_distribution<double> torque(0.0, 10.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, v, tau(m.nj);
    randomState(m, rng, q, v);
    for (int j = 0; j < m.nj; ++j) tau[j] = torque(rng);
    ASSERT_TRUE(control::contactDynamics(m, data, set, cdata, q, v, tau));
    // the feet really are held
    EXPECT_LT((cdata.Jc * cdata.qdd + cdata.Jcdot_v).norm(), 1e-9 * std::max(1.0, cdata.qdd.norm()));
    std::vector<engine::BodyForce> wrenches;
    for (const control::Contact& c : set.contacts) {
      const control::Frame& f = m.frames[c.frame];
      engine::BodyForce w;
      w.body = f.body;
      w.p_W = control::framePlacement(m, data, c.frame).translation();
      w.f_W = cdata.fc.segment<3>(c.row);
      if (c.rows == 6) w.tau_W = cdata.fc.segment<3>(c.row + 3);
      wrenches.push_back(w);
    }
    const Eigen::VectorXd qdd_bullet = world.bulletForwardDynamics(q, v, tau, wrenches);
    EXPECT_LT(relativeError(cdata.qdd, qdd_bullet), 1e-8) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(BothTrees, Trees, ::testing::Values("humanoid", "arm", "jvrc1"));

}  // namespace
}  // namespace pushsim
