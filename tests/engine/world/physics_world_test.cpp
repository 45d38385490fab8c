#include "engine/world/physics_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "control/model/urdf_parser.hpp"
#include "engine/scenario/posture_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

using pushsim::testing::sourcePath;

// a 2 kg box, 0.2 x 0.3 x 0.1 m, with sole frames so it satisfies WorldDef's foot naming
const char* kBoxUrdf = R"(<robot name="box">
  <link name="box">
    <inertial><mass value="2"/>
      <inertia ixx="0.01667" iyy="0.00833" izz="0.02167" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.3 0.1"/></geometry></collision>
  </link>
  <link name="l_sole"/><link name="r_sole"/>
  <joint name="l" type="fixed"><parent link="box"/><child link="l_sole"/></joint>
  <joint name="r" type="fixed"><parent link="box"/><child link="r_sole"/></joint>
</robot>)";

Eigen::VectorXd poseAt(const control::Model& m, const Eigen::Vector3d& p, const Eigen::Quaterniond& quat) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q.head<3>() = p;
  q.segment<4>(3) = quat.coeffs();
  return q;
}

TEST(PhysicsWorld, DroppedBoxComesToRestOnTheGround) {
  const control::Model box = control::parseUrdfString(kBoxUrdf, "box.urdf");
  WorldDef def;
  def.wall.enabled = false;
  PhysicsWorld world(box, def);
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  world.setState(poseAt(box, Eigen::Vector3d(0, 0, 0.5), tilt), Eigen::VectorXd::Zero(6));
  for (int i = 0; i < 3000; ++i) world.step();
  Eigen::VectorXd q, v;
  world.getState(q, v);
  EXPECT_LT(v.norm(), 1e-3);
  // resting on one of its faces: the CoM height is one of the half extents
  const double z = q[2];
  const double d = std::min({std::abs(z - 0.05), std::abs(z - 0.10), std::abs(z - 0.15)});
  EXPECT_LT(d, 2e-3) << "z = " << z;
  EXPECT_NEAR(world.contacts().ground_normal_force, 2.0 * 9.81, 0.02 * 2.0 * 9.81);
}

TEST(PhysicsWorld, StateRoundTripsThroughBullet) {
  const control::Model m = control::parseUrdfFile(sourcePath("assets/humanoid/humanoid.urdf"));
  PhysicsWorld world(m, defaultWorldDef());
  std::srand(7);
  Eigen::VectorXd q = Eigen::VectorXd::Random(m.nq) * 0.5;
  q.segment<4>(3).normalize();
  q[2] += 1.5;
  const Eigen::VectorXd v = Eigen::VectorXd::Random(m.nv);
  world.setState(q, v);
  Eigen::VectorXd q2, v2;
  world.getState(q2, v2);
  // the quaternion may come back with the opposite sign
  if (q2.segment<4>(3).dot(q.segment<4>(3)) < 0) q2.segment<4>(3) *= -1.0;
  EXPECT_LT((q2 - q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((v2 - v).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PhysicsWorld, StandingContactForcesSumToTheWeight) {
  const std::string urdf = sourcePath("assets/humanoid/humanoid.urdf");
  const control::Model m = control::parseUrdfFile(urdf);
  const Posture stand = loadPosture(sourcePath("assets/humanoid/postures.yaml"), "stand", m);
  PhysicsWorld world(m, defaultWorldDef());
  world.setState(stand.q, Eigen::VectorXd::Zero(m.nv));
  // hold the posture with joint PD for 0.5 s, then average the ground force; the gains
  // (those of scenarios/stand.yaml) follow the inertia each joint moves, since explicit
  // damping above 2 I / dt is unstable
  Eigen::VectorXd kp(m.nj), kd(m.nj);
  for (int j = 0; j < m.nj; ++j) {
    const std::string& n = m.joint_names[j];
    auto has = [&](const char* part) { return n.find(part) != std::string::npos; };
    kp[j] = has("wrist") ? 10 : has("elbow") ? 60 : has("shoulder") ? 100 : has("torso") ? 500
          : has("ankle") ? 600 : 800;
    kd[j] = has("wrist") ? 0.2 : has("elbow") ? 2 : has("shoulder") ? 4 : has("torso") ? 20
          : has("ankle") ? 20 : 30;
  }
  Eigen::VectorXd q, v, tau(m.nj);
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < 1000; ++i) {
    world.getState(q, v);
    tau = kp.cwiseProduct((stand.q - q).tail(m.nj)) - kd.cwiseProduct(v.tail(m.nj));
    world.setJointTorques(tau);
    world.step();
    if (i >= 500) {
      sum += world.contacts().ground_normal_force;
      ++n;
    }
  }
  const double weight = m.total_mass * 9.81;
  EXPECT_NEAR(sum / n, weight, 0.01 * weight);
  const ContactReport& c = world.contacts();
  EXPECT_TRUE(c.left_foot.in_contact && c.right_foot.in_contact);
  EXPECT_FALSE(c.non_foot_ground_contact);
  // the centres of pressure lie under the soles, the ZMP between them
  EXPECT_NEAR(c.left_foot.cop_W.y(), 0.1, 0.05);
  EXPECT_NEAR(c.right_foot.cop_W.y(), -0.1, 0.05);
  EXPECT_NEAR(c.zmp_W.y(), 0.0, 0.03);
  EXPECT_NEAR(c.zmp_W.z(), 0.0, 1e-3);
}

TEST(PhysicsWorld, ZeroDampingMeansAFreeBodyKeepsItsMomentum) {
  const control::Model box = control::parseUrdfString(kBoxUrdf, "box.urdf");
  WorldDef def;
  def.wall.enabled = false;
  def.gravity_W.setZero();
  PhysicsWorld world(box, def);
  Eigen::VectorXd v(6);
  v << 1.0, 0.5, 0.0, 0.0, 0.0, 0.0;
  world.setState(poseAt(box, Eigen::Vector3d(0, 0, 2), Eigen::Quaterniond::Identity()), v);
  for (int i = 0; i < 1000; ++i) world.step();
  Eigen::VectorXd q, v1;
  world.getState(q, v1);
  EXPECT_NEAR(v1[0], 1.0, 1e-12);
  EXPECT_NEAR(q[0], 1.0, 1e-9);
}

TEST(PhysicsWorld, InvalidDefinitionsNameTheField) {
  const control::Model box = control::parseUrdfString(kBoxUrdf, "box.urdf");
  WorldDef def;
  def.dt = -1.0;
  try {
    PhysicsWorld world(box, def);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dt"), std::string::npos);
  }
  def = WorldDef{};
  def.left_sole_frame = "nope";
  EXPECT_THROW(PhysicsWorld(box, def), std::invalid_argument);
}

TEST(PhysicsWorld, PushOnTheWallSideMakesWallContact) {
  const control::Model box = control::parseUrdfString(kBoxUrdf, "box.urdf");
  WorldDef def;  // the default wall: face at y = 0.6 m
  PhysicsWorld world(box, def);
  world.setState(poseAt(box, Eigen::Vector3d(0, 0.3, 0.05), Eigen::Quaterniond::Identity()),
                 Eigen::VectorXd::Zero(6));
  bool touched = false;
  for (int i = 0; i < 1500 && !touched; ++i) {
    world.addBodyForce({0, world.bodyPose(0).translation(), Eigen::Vector3d(0, 40, 0)});
    world.step();
    touched = world.contacts().wall_contact;
  }
  EXPECT_TRUE(touched);
}

// a joint driven into its stop with its full effort stays at the stop: the URDF limits are
// Bullet's limit constraints, and a controller that pushes through them (an ID-QP does not know
// them) must not move the joint past them. Bullet's stop is soft (its error reduction): it
// gives 0.06 rad to the full effort. Before every link had a collider, the joints whose child
// link has no shape (torso, shoulders, hips, ankle pitch) turned 7-12 rad through their stops
// here
TEST(PhysicsWorld, JointStopsHoldAgainstTheFullEffort) {
  const control::Model m = control::parseUrdfFile(sourcePath("assets/humanoid/humanoid.urdf"));
  const Posture stand = loadPosture(sourcePath("assets/humanoid/postures.yaml"), "stand", m);
  for (const char* name : {"torso_aa", "l_shoulder_aa", "l_elbow"}) {
    for (double sign : {-1.0, 1.0}) {
      PhysicsWorld world(m, defaultWorldDef());
      world.setState(stand.q, Eigen::VectorXd::Zero(m.nv));
      const int j = m.jointIndex(name);
      const auto body = std::find_if(m.bodies.begin(), m.bodies.end(),
                                     [&](const control::Body& b) { return b.joint_name == name; });
      ASSERT_NE(body, m.bodies.end());
      const control::JointLimits& lim = body->limits;
      Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nj), q, v;
      double worst = 0.0;
      for (int i = 0; i < 500; ++i) {
        world.getState(q, v);
        tau[j] = sign * lim.effort;
        world.setJointTorques(tau);
        world.step();
        world.getState(q, v);
        const double qj = q[m.nq - m.nj + j];
        worst = std::max({worst, lim.lower - qj, qj - lim.upper});
      }
      EXPECT_LT(worst, 0.1) << name << " pushed " << sign;
    }
  }
}

}  // namespace
}  // namespace pushsim::engine
