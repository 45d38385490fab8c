// Faults (engine/world/fault.hpp) as the controller and the physics meet them: the injector's
// changes to the readings and torques, and in Bullet a payload's weight on the ground, ice under
// the feet, and a knee that loses its torque briefly (survived) or for half a second (a fall).
#include "app/runner/fault_injector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/runner/sim_loop.hpp"
#include "app/runner/tick_log.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using engine::FaultDef;
using engine::FaultType;
using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

std::shared_ptr<const control::Model> humanoid() {
  TempDir dir;
  return engine::loadScenario(dir.write("s.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") + "\n"))
      .model;
}

FaultDef fault(FaultType type, const std::string& joint, double start, double duration) {
  FaultDef f;
  f.name = std::string(engine::toString(type));
  f.type = type;
  f.joint = joint;
  f.start = start;
  f.duration = duration;
  return f;
}

control::Sensors sensorsOf(const control::Model& m, double q, double v) {
  control::Sensors s;
  s.q = Eigen::VectorXd::Constant(m.nq, q);
  s.v = Eigen::VectorXd::Constant(m.nv, v);
  s.left_foot_normal_force = 300.0;
  s.right_foot_normal_force = 310.0;
  s.left_foot_cop_W.setZero();
  s.right_foot_cop_W.setZero();
  return s;
}

TEST(FaultInjector, SensorFaultsChangeOnlyTheirJointInTheirWindow) {
  const auto model = humanoid();
  const control::Model& m = *model;
  const int knee = m.jointIndex("r_knee"), hip = m.jointIndex("l_hip_fe");
  const Eigen::Index qk = m.nq - m.nj + knee, vk = m.nv - m.nj + knee;
  const Eigen::Index qh = m.nq - m.nj + hip;
  FaultDef stuck = fault(FaultType::SensorStuck, "r_knee", 1.0, 0.5);
  FaultDef bias = fault(FaultType::SensorBias, "l_hip_fe", 0.0, 2.0);
  bias.bias = 0.05;
  FaultDef zero;
  zero.name = "fsr";
  zero.type = FaultType::FootSensorZero;
  zero.foot = "right";
  zero.start = 1.2;
  FaultInjector inj(m, {stuck, bias, zero}, 1, 2);
  // before the stuck window: the knee reads what it is
  control::Sensors s = sensorsOf(m, 0.3, 0.1);
  inj.corruptSensors(0.5, s);
  EXPECT_EQ(s.q[qk], 0.3);
  EXPECT_EQ(s.v[vk], 0.1);
  EXPECT_EQ(s.q[qh], 0.35);  // the bias from 0 s
  EXPECT_EQ(inj.active()[0], 0.0);
  EXPECT_EQ(inj.active()[1], 1.0);
  // at the onset the encoder holds 0.4 and its velocity reads 0, while the joint moves on
  s = sensorsOf(m, 0.4, 0.2);
  inj.corruptSensors(1.0, s);
  EXPECT_EQ(s.q[qk], 0.4);
  EXPECT_EQ(s.v[vk], 0.0);
  s = sensorsOf(m, 0.7, 0.2);
  inj.corruptSensors(1.3, s);
  EXPECT_EQ(s.q[qk], 0.4);
  EXPECT_EQ(s.v[vk], 0.0);
  EXPECT_EQ(s.right_foot_normal_force, 0.0);
  EXPECT_TRUE(std::isnan(s.right_foot_cop_W.x()));
  EXPECT_EQ(s.left_foot_normal_force, 300.0);
  // the other joints and the window's end
  for (Eigen::Index i = m.nq - m.nj; i < m.nq; ++i) {
    if (i != qk && i != qh) {
      EXPECT_EQ(s.q[i], 0.7) << i;
    }
  }
  s = sensorsOf(m, 0.8, 0.2);
  inj.corruptSensors(1.5, s);
  EXPECT_EQ(s.q[qk], 0.8);
  EXPECT_EQ(inj.firstActive()[0], 1.0);
  EXPECT_EQ(inj.lastActive()[0], 1.3);
}

TEST(FaultInjector, NoiseHasItsStandardDeviationAndReplaysFromItsSeed) {
  const auto model = humanoid();
  const control::Model& m = *model;
  FaultDef noise = fault(FaultType::SensorNoise, "r_knee", 0.0, std::numeric_limits<double>::infinity());
  noise.std_q = 0.01;
  noise.std_v = 0.5;
  noise.seed = 7;
  FaultInjector a(m, {noise}, 1, 2), b(m, {noise}, 1, 2);
  const Eigen::Index qk = m.nq - m.nj + m.jointIndex("r_knee"), vk = m.nv - m.nj + m.jointIndex("r_knee");
  const int n = 20000;
  double sq = 0.0, sq2 = 0.0, sv2 = 0.0;
  for (int k = 0; k < n; ++k) {
    control::Sensors s = sensorsOf(m, 0.0, 0.0), r = sensorsOf(m, 0.0, 0.0);
    a.corruptSensors(1e-3 * k, s);
    b.corruptSensors(1e-3 * k, r);
    ASSERT_EQ(s.q[qk], r.q[qk]);
    sq += s.q[qk];
    sq2 += s.q[qk] * s.q[qk];
    sv2 += s.v[vk] * s.v[vk];
  }
  // mean within 4 standard errors, standard deviations within 3 %
  EXPECT_LT(std::abs(sq / n), 4.0 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sq2 / n), 0.01, 3e-4);
  EXPECT_NEAR(std::sqrt(sv2 / n), 0.5, 0.015);
}

TEST(FaultInjector, TorqueFaultsActOnTheirJointOnly) {
  const auto model = humanoid();
  const control::Model& m = *model;
  FaultDef loss = fault(FaultType::TorqueLoss, "r_knee", 1.0, 1.0);
  FaultDef limit = fault(FaultType::TorqueLimit, "l_knee", 1.0, 1.0);
  limit.limit = 20.0;
  FaultInjector inj(m, {loss, limit}, 1, 2);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(m.nj, -50.0);
  inj.corruptTorques(0.9, tau);
  EXPECT_EQ(tau, Eigen::VectorXd::Constant(m.nj, -50.0));
  inj.corruptTorques(1.5, tau);
  EXPECT_EQ(tau[m.jointIndex("r_knee")], 0.0);
  EXPECT_EQ(tau[m.jointIndex("l_knee")], -20.0);
  EXPECT_EQ(tau[m.jointIndex("l_hip_fe")], -50.0);
  EXPECT_THROW(FaultInjector(m, {fault(FaultType::TorqueLoss, "tail", 0.0, 1.0)}, 1, 2), std::invalid_argument);
}

// standing under lqr_momentum (the double-support push scenario without its pushes)
std::string standing(const std::string& extra, double duration = 3.0) {
  return "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
         "\n  posture: stand_centered\nworld:\n  wall: {enabled: false}\nduration: " + std::to_string(duration) +
         "\ncontroller:\n  type: lqr_momentum\n" + extra;
}

// the ground carries the payload once it is on: (m + 8 kg) g, where the controller's model
// still weighs 62.5 kg; and the log marks the fault's window
TEST(FaultsInBullet, APayloadWeighsOnTheGroundAndIsLogged) {
  TempDir dir;
  SimLoop loop(engine::loadScenario(dir.write("p.yaml", standing(
      "faults:\n  - {name: bag, type: payload, link: chest, mass: 8, start: 1.0, duration: 1.0}\n"))));
  const std::vector<std::string> columns = logColumns(loop);
  const auto col = std::find(columns.begin(), columns.end(), "fault_bag");
  ASSERT_NE(col, columns.end());
  Eigen::VectorXd row(static_cast<Eigen::Index>(columns.size()));
  const double g = 9.81, m = loop.model().total_mass;
  double before = 0.0, during = 0.0, after = 0.0;
  while (!loop.finished()) {
    loop.tick();
    fillLogRow(loop, row);
    const double t = loop.time();
    const double fz = loop.world().contacts().left_foot.normal_force + loop.world().contacts().right_foot.normal_force;
    const double flag = row[col - columns.begin()];
    EXPECT_EQ(flag, t - 1e-3 >= 1.0 - 1e-9 && t - 1e-3 < 2.0 - 1e-9 ? 1.0 : 0.0) << t;
    // the mean force over the last 0.2 s of each interval (the first transients left out)
    if (t > 0.8 && t <= 1.0) before += fz / 200.0;
    if (t > 1.8 && t <= 2.0) during += fz / 200.0;
    if (t > 2.8 && t <= 3.0) after += fz / 200.0;
  }
  EXPECT_FALSE(loop.fall().fell);
  EXPECT_NEAR(before, m * g, 0.01 * m * g);
  EXPECT_NEAR(during, (m + 8.0) * g, 0.01 * m * g);
  EXPECT_NEAR(after, m * g, 0.01 * m * g);
}

// a sideways push of 8 N s: on the ground's friction the soles stay put; on ice (0.05 x) under
// both feet they slide
TEST(FaultsInBullet, OnIceTheSolesSlideUnderASidewaysPush) {
  TempDir dir;
  const std::string push =
      "pushes:\n  - {link: chest, point: [0, 0, 0.2], direction: [0, 1, 0], start: 1.2, force: 80, duration: 0.1}\n";
  SimLoop dry(engine::loadScenario(dir.write("dry.yaml", standing(push))));
  while (!dry.finished()) dry.tick();
  SimLoop ice(engine::loadScenario(dir.write("ice.yaml", standing(push +
      "faults:\n  - {type: friction, foot: left, friction: 0.05, start: 1.0}\n"
      "  - {type: friction, foot: right, friction: 0.05, start: 1.0}\n"))));
  while (!ice.finished()) ice.tick();
  EXPECT_LT(dry.maxSoleSlide().maxCoeff(), 0.005);
  EXPECT_GT(ice.maxSoleSlide().maxCoeff(), 0.02);
}

// the right knee's actuator gives nothing: for 0.1 s the robot sags and recovers, for 0.5 s
// the knee folds and it falls (the fault scenarios' documented outcomes)
TEST(FaultsInBullet, ABriefKneeTorqueLossIsSurvivedALongOneIsAFall) {
  TempDir dir;
  const auto run = [&](double duration) {
    SimLoop loop(engine::loadScenario(dir.write("k.yaml", standing(
        "faults:\n  - {type: torque_loss, joint: r_knee, start: 1.0, duration: " + std::to_string(duration) + "}\n"))));
    while (!loop.finished()) loop.tick();
    return loop.fall().fell;
  };
  EXPECT_FALSE(run(0.1));
  EXPECT_TRUE(run(0.5));
}

// the shipped fault scenarios end as their files say: two survived, one a fall
TEST(FaultsInBullet, TheShippedFaultScenariosEndAsDocumented) {
  const auto run = [](const std::string& name) {
    auto loop = std::make_unique<SimLoop>(engine::loadScenario(sourcePath("scenarios/" + name + ".yaml")));
    while (!loop->finished()) loop->tick();
    return loop;
  };
  const auto knee = run("fault_knee_torque_loss");
  EXPECT_FALSE(knee->fall().fell);
  EXPECT_LT(knee->maxComDeviation(), 0.01);
  ASSERT_NE(knee->faults(), nullptr);
  EXPECT_EQ(knee->faults()->firstActive()[0], 1.0);
  const auto walk = run("fault_walk_backpack");
  EXPECT_FALSE(walk->fall().fell);
  EXPECT_EQ(walk->walkingFigures()->steps_landed, 10);
  const auto ice = run("fault_ice_push");
  EXPECT_TRUE(ice->fall().fell);
  EXPECT_GT(ice->maxSoleSlide().maxCoeff(), 0.1);
}

}  // namespace
}  // namespace pushsim::app
