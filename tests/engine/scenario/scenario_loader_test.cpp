#include "engine/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <sys/stat.h>

#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

std::string robotBlock() {
  return "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") + "\n";
}

// the message of the ScenarioError thrown when loading `yaml`
std::string loadError(const TempDir& dir, const std::string& yaml) {
  const std::string path = dir.write("s.yaml", yaml);
  try {
    loadScenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

TEST(ScenarioLoader, MinimalScenarioGetsDocumentedDefaults) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("s.yaml", robotBlock()));
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.model->nj, 31);
  EXPECT_DOUBLE_EQ(s.world.dt, 1e-3);
  EXPECT_DOUBLE_EQ(s.duration, 10.0);
  EXPECT_EQ(s.controller.type, "pd_posture");
  EXPECT_EQ(s.posture_name, "stand");
  EXPECT_TRUE(s.left_support && s.right_support);
  EXPECT_EQ(s.q0.size(), s.model->nq);
}

TEST(ScenarioLoader, ShippedScenariosLoad) {
  for (const char* name : {"stand", "wall_push", "recorded_push"}) {
    SCOPED_TRACE(name);
    const Scenario s = loadScenario(sourcePath(std::string("scenarios/") + name + ".yaml"));
    EXPECT_GT(s.duration, 0.0);
  }
}

// random_pushes: generated at load after the listed pushes, from the scenario's seed unless
// the section has its own; its errors name the file, the line and the key
TEST(ScenarioLoader, RandomPushesAreGeneratedFromTheSeedAndCheckedLikeTheRest) {
  TempDir dir;
  const std::string section = "duration: 20\nseed: 5\nrandom_pushes:\n  force: [40, 80]\n  duration: 0.1\n"
                              "  interval: [1, 2]\n  start: 1.0\n  cone: {axis: [0, 1, 0], half_angle: 20}\n";
  const Scenario a = loadScenario(dir.write("a.yaml", robotBlock() + section));
  const Scenario b = loadScenario(dir.write("b.yaml", robotBlock() + section));
  ASSERT_GE(a.pushes.size(), 6u);
  ASSERT_EQ(a.pushes.size(), b.pushes.size());
  for (std::size_t i = 0; i < a.pushes.size(); ++i) {
    EXPECT_EQ(a.pushes[i].start, b.pushes[i].start);
    EXPECT_EQ(a.pushes[i].link, "chest");
    EXPECT_GE(a.pushes[i].force, 40.0);
    EXPECT_LE(a.pushes[i].force, 80.0);
    EXPECT_LT(a.pushes[i].start, 20.0);
    EXPECT_GT(a.pushes[i].direction_W.y(), std::cos(20.0 * 3.14159265358979 / 180.0) - 1e-9);
  }
  const Scenario c = loadScenario(dir.write("c.yaml", robotBlock() + "duration: 20\nseed: 6\nrandom_pushes:\n"
                                                              "  force: [40, 80]\n  interval: [1, 2]\n"));
  EXPECT_NE(c.pushes[0].start, a.pushes[0].start);
  // errors
  std::string msg = loadError(dir, robotBlock() + "random_pushes:\n  force: [80, 40]\n");
  EXPECT_NE(msg.find("s.yaml:4:10: random_pushes.force"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "random_pushes:\n  force: 50\n  links: [wing]\n");
  EXPECT_NE(msg.find("random_pushes.links"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no link 'wing'"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "random_pushes:\n  force: 50\n  directions: [[1, 0, 0]]\n  cone: {axis: [1, 0, 0], half_angle: 5}\n");
  EXPECT_NE(msg.find("not both"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "random_pushes:\n  force: 50\n  spin: 3\n");
  EXPECT_NE(msg.find("random_pushes.spin"), std::string::npos) << msg;
}

// faults: each type takes its own keys; a key another type takes, an unknown joint or link, a
// missing value or a second fault of the same name is an error at its line and key
TEST(ScenarioLoader, FaultsAreLoadedWithTheKeysOfTheirType) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("f.yaml", robotBlock() +
      "seed: 3\nfaults:\n"
      "  - {name: knee, type: torque_loss, joint: r_knee, start: 1.0, duration: 0.2}\n"
      "  - {type: sensor_noise, joint: l_knee, std_q: 0.01, start: 0.5}\n"
      "  - {name: ice, type: friction, foot: left, friction: 0.05, start: 2}\n"
      "  - {name: bag, type: payload, link: chest, mass: 5, start: 0}\n"));
  ASSERT_EQ(s.faults.size(), 4u);
  EXPECT_EQ(s.faults[0].type, FaultType::TorqueLoss);
  EXPECT_EQ(s.faults[0].joint, "r_knee");
  EXPECT_EQ(s.faults[0].duration, 0.2);
  EXPECT_EQ(s.faults[1].name, "fault1");
  EXPECT_EQ(s.faults[1].std_q, 0.01);
  EXPECT_EQ(s.faults[1].std_v, 0.0);
  EXPECT_TRUE(std::isinf(s.faults[1].duration));
  EXPECT_EQ(s.faults[2].foot, "left");
  EXPECT_EQ(s.faults[3].mass, 5.0);
  // the noise's stream comes from the scenario's seed: another seed, another stream
  const Scenario t = loadScenario(dir.write("g.yaml", robotBlock() +
      "seed: 4\nfaults:\n  - {type: sensor_noise, joint: l_knee, std_q: 0.01, start: 0.5}\n"));
  EXPECT_NE(t.faults[0].seed, s.faults[1].seed);

  std::string msg = loadError(dir, robotBlock() + "faults:\n  - {type: torque_loss, joint: r_kneee, start: 1}\n");
  EXPECT_NE(msg.find("s.yaml:4:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("faults[0].joint"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no actuated joint 'r_kneee'"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {type: torque_loss, joint: r_knee, mass: 3, start: 1}\n");
  EXPECT_NE(msg.find("faults[0].mass"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not take 'mass'"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {type: torque_limit, joint: r_knee, start: 1}\n");
  EXPECT_NE(msg.find("needs 'limit'"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {type: melt, start: 1}\n");
  EXPECT_NE(msg.find("faults[0].type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("torque_loss"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {type: friction, foot: middle, friction: 0.1, start: 1}\n");
  EXPECT_NE(msg.find("expected left or right"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {type: payload, link: chest, mass: -2, start: 1}\n");
  EXPECT_NE(msg.find("mass"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {name: a, type: foot_sensor_zero, foot: left, start: 1}\n"
                                      "  - {name: a, type: foot_sensor_zero, foot: right, start: 1}\n");
  EXPECT_NE(msg.find("faults[1].name"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {type: sensor_noise, joint: r_knee, start: 1}\n");
  EXPECT_NE(msg.find("std_q, std_v or both"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "faults:\n  - {type: sensor_bias, joint: r_knee, bias: 0.1, start: 1, duration: .inf}\n");
  EXPECT_NE(msg.find("faults[0].duration"), std::string::npos) << msg;
}

TEST(ScenarioLoader, UnknownKeyIsReportedWithLineAndColumn) {
  TempDir dir;
  const std::string msg = loadError(dir, robotBlock() + "world:\n  dt: 0.001\n  gravty: [0, 0, -9.81]\n");
  EXPECT_NE(msg.find("s.yaml:5:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("world.gravty"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
}

TEST(ScenarioLoader, UnknownTopLevelKey) {
  TempDir dir;
  const std::string msg = loadError(dir, robotBlock() + "durration: 3\n");
  EXPECT_NE(msg.find("s.yaml:3:1"), std::string::npos) << msg;
}

TEST(ScenarioLoader, WrongTypesAreErrors) {
  TempDir dir;
  EXPECT_NE(loadError(dir, robotBlock() + "duration: ten\n").find("expected a number"),
            std::string::npos);
  EXPECT_NE(loadError(dir, robotBlock() + "world: [1, 2]\n").find("expected a map"),
            std::string::npos);
  EXPECT_NE(loadError(dir, robotBlock() + "world:\n  substeps: 1.5\n").find("integer"),
            std::string::npos);
  EXPECT_NE(loadError(dir, robotBlock() + "world:\n  wall: {enabled: yes please}\n")
                .find("true or false"),
            std::string::npos);
  EXPECT_NE(loadError(dir, robotBlock() + "world:\n  gravity: [0, -9.81]\n").find("3 numbers"),
            std::string::npos);
}

TEST(ScenarioLoader, OutOfRangeAndNonFiniteNumbers) {
  TempDir dir;
  struct Case {
    std::string yaml, key;
  } cases[] = {
      {"world:\n  dt: 0\n", "world.dt"},
      {"world:\n  dt: -0.001\n", "world.dt"},
      {"world:\n  dt: .nan\n", "world.dt"},
      {"world:\n  ground: {friction: -0.5}\n", "world.ground.friction"},
      {"world:\n  wall: {friction: -1}\n", "world.wall.friction"},
      {"duration: -1\n", "duration"},
      {"duration: .inf\n", "duration"},
      {"controller: {type: pd_posture, kp: -5}\n", "controller.kp"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string msg = loadError(dir, robotBlock() + c.yaml);
    EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
  }
}

TEST(ScenarioLoader, MissingFilesAreNamed) {
  TempDir dir;
  std::string msg = loadError(dir, "robot:\n  urdf: nowhere.urdf\n");
  EXPECT_NE(msg.find("nowhere.urdf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("robot.urdf"), std::string::npos) << msg;

  msg = loadError(dir, robotBlock() +
                           "pushes:\n  - {link: chest, start: 1, profile: recorded, file: none.csv}\n");
  EXPECT_NE(msg.find("none.csv"), std::string::npos) << msg;

  // a URDF whose mesh is missing
  const std::string urdf = dir.write("bad_mesh.urdf", R"(<robot name="r">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/gone.obj"/></geometry></visual></link></robot>)");
  msg = loadError(dir, "robot:\n  urdf: " + urdf + "\n");
  EXPECT_NE(msg.find("gone.obj"), std::string::npos) << msg;

  EXPECT_THROW(loadScenario((dir.path() / "absent.yaml").string()), ScenarioError);
}

TEST(ScenarioLoader, PushOnMissingLink) {
  TempDir dir;
  const std::string msg =
      loadError(dir, robotBlock() + "pushes:\n  - {link: tail, start: 1, direction: [0, 1, 0], "
                                    "force: 100, duration: 0.1}\n");
  EXPECT_NE(msg.find("pushes[0].link"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'tail'"), std::string::npos) << msg;
}

TEST(ScenarioLoader, PushFieldsAreChecked) {
  TempDir dir;
  const std::string base = robotBlock() + "pushes:\n  - {link: chest, start: 1, ";
  EXPECT_NE(loadError(dir, base + "direction: [0, 0, 0], force: 100, duration: 0.1}\n")
                .find("direction"),
            std::string::npos);
  EXPECT_NE(loadError(dir, base + "direction: [0, 1, 0], force: 100, duration: -0.1}\n")
                .find("duration"),
            std::string::npos);
  EXPECT_NE(loadError(dir, base + "direction: [0, 1, 0], force: 100, duration: 0.1, "
                                  "profile: square}\n")
                .find("profile"),
            std::string::npos);
  EXPECT_NE(loadError(dir, base + "direction: [0, 1, 0], duration: 0.1}\n").find("force"),
            std::string::npos);
}

TEST(ScenarioLoader, BadCsvCellsNameFileLineAndColumn) {
  TempDir dir;
  dir.write("p.csv", "t,fx,fy,fz\n0,0,0,0\n0.05,0,abc,0\n");
  std::string msg = loadError(dir, robotBlock() + "pushes:\n  - {link: chest, start: 1, "
                                                  "profile: recorded, file: p.csv}\n");
  EXPECT_NE(msg.find("p.csv:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'fy'"), std::string::npos) << msg;

  dir.write("p.csv", "t,fx,fy\n0,0,0\n1,0,0\n");
  msg = loadError(dir, robotBlock() + "pushes:\n  - {link: chest, start: 1, profile: recorded, "
                                      "file: p.csv}\n");
  EXPECT_NE(msg.find("missing column 'fz'"), std::string::npos) << msg;

  dir.write("p.csv", "t,fx,fy,fz\n0,0,0,0\n0,1,0,0\n");
  msg = loadError(dir, robotBlock() + "pushes:\n  - {link: chest, start: 1, profile: recorded, "
                                      "file: p.csv}\n");
  EXPECT_NE(msg.find("increase"), std::string::npos) << msg;
}

TEST(ScenarioLoader, UnknownControllerListsTheAvailableOnes) {
  TempDir dir;
  const std::string msg = loadError(dir, robotBlock() + "controller: {type: magic}\n");
  EXPECT_NE(msg.find("magic"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pd_posture"), std::string::npos) << msg;
}

TEST(ScenarioLoader, PerJointParametersTakeGlobPatternsInFileOrder) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write(
      "s.yaml", robotBlock() + "controller:\n  type: pd_posture\n  kp: {\"*\": 100, \"*_knee\": 700, l_knee: 650}\n"));
  const control::Model& m = *s.model;
  const Eigen::VectorXd& kp = s.controller.params.at("kp");
  EXPECT_DOUBLE_EQ(kp[m.jointIndex("l_knee")], 650.0);
  EXPECT_DOUBLE_EQ(kp[m.jointIndex("r_knee")], 700.0);
  EXPECT_DOUBLE_EQ(kp[m.jointIndex("torso_fe")], 100.0);
  const std::string msg =
      [&] { return loadError(dir, robotBlock() + "controller: {kp: {\"*_tail\": 3}}\n"); }();
  EXPECT_NE(msg.find("matches no joint"), std::string::npos) << msg;
}

TEST(ScenarioLoader, ContactGridLiesOnTheWallFaceTowardsTheRobot) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write(
      "s.yaml", robotBlock() + "world:\n  wall: {position: [0, 0.65, 1.0], size: [4, 0.1, 2]}\n"
                               "  contact_points:\n    grid: {along: [-0.2, 0.2, 3], height: [0.8, 1.2, 2]}\n"));
  ASSERT_EQ(s.world.contact_points.size(), 6u);
  for (const ContactPointDef& c : s.world.contact_points) {
    EXPECT_NEAR(c.p_W.y(), 0.6, 1e-12);
    EXPECT_NEAR(c.normal_W.y(), -1.0, 1e-12);
  }
  EXPECT_NEAR(s.world.contact_points.front().p_W.x(), -0.2, 1e-12);
  EXPECT_NEAR(s.world.contact_points.back().p_W.z(), 1.2, 1e-12);
}

// the reach check's lookahead: seconds in [0, 2], and only with contact points to look at
TEST(ScenarioLoader, TheContactReachLookaheadIsCheckedAtItsKey) {
  TempDir dir;
  const std::string wall = "world:\n  wall: {position: [0, 0.65, 1.0], size: [4, 0.1, 2]}\n  contact_points:\n";
  const std::string grid = "    grid: {along: [-0.2, 0.2, 3], height: [0.8, 1.2, 2]}\n";
  const Scenario s = loadScenario(dir.write("s.yaml", robotBlock() + wall + grid + "    lookahead: 0.6\n"));
  EXPECT_DOUBLE_EQ(s.world.contact_reach_lookahead, 0.6);
  EXPECT_DOUBLE_EQ(loadScenario(dir.write("z.yaml", robotBlock() + wall + grid)).world.contact_reach_lookahead, 0.0);
  std::string msg = loadError(dir, robotBlock() + wall + grid + "    lookahead: 2.5\n");
  EXPECT_NE(msg.find("world.contact_points.lookahead: must be in [0, 2] [s]"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + wall + grid + "    lookahead: -0.1\n");
  EXPECT_NE(msg.find("world.contact_points.lookahead: must be in [0, 2] [s]"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + wall + "    lookahead: 0.5\n");
  EXPECT_NE(msg.find("world.contact_points.lookahead: needs contact points"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + wall + "    points: []\n    lookahead: 0.5\n");
  EXPECT_NE(msg.find("world.contact_points.lookahead: needs contact points"), std::string::npos) << msg;
}

TEST(ScenarioLoader, HashChangesWithAnyReferencedFile) {
  TempDir dir;
  dir.write("p.csv", "t,fx,fy,fz\n0,0,0,0\n0.1,0,100,0\n");
  const std::string yaml = robotBlock() + "pushes:\n  - {link: chest, start: 1, profile: recorded, file: p.csv}\n";
  const std::uint64_t h1 = loadScenario(dir.write("s.yaml", yaml)).hash;
  EXPECT_EQ(h1, loadScenario(dir.write("s.yaml", yaml)).hash);
  dir.write("p.csv", "t,fx,fy,fz\n0,0,0,0\n0.1,0,101,0\n");
  EXPECT_NE(h1, loadScenario(dir.write("s.yaml", yaml)).hash);
}

TEST(ScenarioLoader, ActuationChoicesSetTheDefaultsOfTheOtherKeys) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write(
      "s.yaml", robotBlock() + "actuation:\n  loop: eq2_1\n  sensing: robot\n  cutoff: 30\n"));
  EXPECT_EQ(s.actuation.torque_loop.source, control::TorqueSource::Hydraulic);
  EXPECT_DOUBLE_EQ(s.actuation.torque_loop.inner_rate, 1000.0);  // the eq. 2.1 loop
  EXPECT_GT(s.actuation.torque_loop.k_vc[0], 0.0);
  EXPECT_DOUBLE_EQ(s.actuation.joint_sensing.cutoff, 30.0);
  EXPECT_TRUE(s.actuation.joint_sensing.filter_velocity);
  EXPECT_GT(s.actuation.joint_sensing.position_noise_std, 0.0);

  const Scenario ideal = loadScenario(dir.write("i.yaml", robotBlock()));
  EXPECT_EQ(ideal.actuation.torque_loop.source, control::TorqueSource::Ideal);
  EXPECT_FALSE(ideal.actuation.joint_sensing.filter_position);

  std::string msg = loadError(dir, robotBlock() + "actuation: {loop: magic}\n");
  EXPECT_NE(msg.find("actuation.loop"), std::string::npos) << msg;
  EXPECT_NE(msg.find("eq2_2"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "actuation: {cutoff: -3}\n");
  EXPECT_NE(msg.find("actuation.cutoff"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "actuation: {filter_velocity: maybe}\n");
  EXPECT_NE(msg.find("false, true"), std::string::npos) << msg;
}

TEST(ScenarioLoader, MalformedYamlNamesTheLine) {
  TempDir dir;
  const std::string msg = loadError(dir, robotBlock() + "world: {dt: 0.001\n");
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
  EXPECT_NE(msg.find("s.yaml:"), std::string::npos) << msg;
}

// a URDF without postures.yaml beside it: the message names the default the loader looked for
// and what the file must hold
TEST(ScenarioLoader, AMissingDefaultPosturesFileSaysWhatItMustHold) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "robot");
  std::filesystem::create_symlink(sourcePath("assets/humanoid/humanoid.urdf"), dir.path() / "robot" / "humanoid.urdf");
  std::filesystem::create_directory_symlink(sourcePath("assets/humanoid/meshes"), dir.path() / "robot" / "meshes");
  const std::string msg = loadError(dir, "robot:\n  urdf: robot/humanoid.urdf\n");
  EXPECT_NE(msg.find("s.yaml:2:9: robot.urdf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("robot.postures is not set"), std::string::npos) << msg;
  EXPECT_NE(msg.find("postures.yaml beside the URDF"), std::string::npos) << msg;
  EXPECT_NE(msg.find("base_orientation"), std::string::npos) << msg;
}

// issue 18's findings: a glob entry is checked on its own, even when a later one overrides it;
// a count must be a whole number
TEST(ScenarioLoader, EveryGlobEntryAndEveryCountIsChecked) {
  TempDir dir;
  std::string msg = loadError(dir, robotBlock() + "controller:\n  type: pd_posture\n  kp: {\"*\": -1, \"*_knee\": 800}\n");
  EXPECT_NE(msg.find("s.yaml:5:13: controller.kp.*: value -1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("is outside"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "actuation:\n  loop: eq2_2\n  delay_steps: 2.5\n");
  EXPECT_NE(msg.find("s.yaml:5:16: actuation.delay_steps"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must be a whole number"), std::string::npos) << msg;
  // a whole number still loads
  const Scenario ok = loadScenario(dir.write("ok.yaml", robotBlock() + "actuation:\n  loop: eq2_2\n  delay_steps: 3\n"));
  EXPECT_DOUBLE_EQ(ok.actuation.params.at("delay_steps")[0], 3.0);
}

// a quoted number or boolean is text: refused, not read as what it looks like (issue 18)
TEST(ScenarioLoader, QuotedNumbersAndBooleansAreErrors) {
  TempDir dir;
  std::string msg = loadError(dir, robotBlock() + "duration: \"0.3\"\n");
  EXPECT_NE(msg.find("s.yaml:3:11: duration: expected a number, got the quoted text \"0.3\""), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "world:\n  wall: {enabled: 'false'}\n");
  EXPECT_NE(msg.find("world.wall.enabled: expected true or false, got the quoted text"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "world:\n  substeps: \"2\"\n");
  EXPECT_NE(msg.find("world.substeps: expected an integer, got the quoted text"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "seed: \"7\"\n");
  EXPECT_NE(msg.find("s.yaml:3:7: seed: expected a non-negative integer, got the quoted text \"7\""), std::string::npos)
      << msg;
}

// yaml-cpp keeps a repeated key and a lookup finds the first: refused instead (issue 18); and a
// key that is a list is not plain text
TEST(ScenarioLoader, DuplicateAndNonScalarKeysAreErrors) {
  TempDir dir;
  std::string msg = loadError(dir, robotBlock() + "duration: 3\nduration: 5\n");
  EXPECT_NE(msg.find("s.yaml:4:1: duration: duplicate key"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "controller:\n  type: pd_posture\n  kp: {l_knee: 100, l_knee: 200}\n");
  EXPECT_NE(msg.find("controller.kp.l_knee: duplicate key"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "world:\n  ? [a, b]\n  : 1\n");
  EXPECT_NE(msg.find("s.yaml:4:5: world: a map key must be plain text"), std::string::npos) << msg;
}

// one scenario is one YAML document: a second one is an error even when well-formed, and a
// malformed one after the first is reported (issue 18)
TEST(ScenarioLoader, TrailingDocumentsAreErrors) {
  TempDir dir;
  std::string msg = loadError(dir, robotBlock() + "---\nduration: 3\n");
  EXPECT_NE(msg.find("s.yaml:4:1: the file holds 2 YAML documents"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "---\n[unclosed\n");
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
}

// an input path that is a folder or a FIFO is refused at once (a FIFO blocked for ever; issue 18)
TEST(ScenarioLoader, InputsMustBeRegularFiles) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "folder.yaml");
  try {
    loadScenario((dir.path() / "folder.yaml").string());
    FAIL() << "a folder loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("folder.yaml: is a folder, not a YAML file"), std::string::npos) << e.what();
  }
  const std::filesystem::path fifo = dir.path() / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    loadScenario(fifo.string());
    FAIL() << "a FIFO loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a regular file"), std::string::npos) << e.what();
  }
  std::filesystem::create_directories(dir.path() / "push.csv");
  const std::string msg = loadError(dir, robotBlock() + "pushes:\n  - {link: chest, start: 1.0, profile: recorded, file: " +
                                             (dir.path() / "push.csv").string() + "}\n");
  EXPECT_NE(msg.find("pushes[0].file: '" + (dir.path() / "push.csv").string() + "' is a folder, not a file"),
            std::string::npos) << msg;
}

// yaml-cpp loaded 'name: "abc' and a line break as "abc " (issue 18); a quote left open runs to
// the end of the file, wherever it was opened, and is reported there
TEST(ScenarioLoader, AQuoteLeftOpenIsAnError) {
  TempDir dir;
  std::string msg = loadError(dir, robotBlock() + "name: \"abc\n");
  EXPECT_NE(msg.find("s.yaml:3:11: malformed YAML"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a closing quote is missing"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "name: 'abc\nduration: 3\n\n");
  EXPECT_NE(msg.find("a closing quote is missing"), std::string::npos) << msg;
  // closed quotes and a block scalar that keeps its trailing line breaks load as written
  const Scenario s = loadScenario(dir.write("ok.yaml", robotBlock() + "name: \"abc\"\ndescription: |+\n  x\n\n"));
  EXPECT_EQ(s.name, "abc");
  EXPECT_EQ(s.description, "x\n\n");
}

// yaml-cpp's own message for its nesting limit is "bad file" (issue 18)
TEST(ScenarioLoader, DeepNestingSaysSo) {
  TempDir dir;
  const std::string msg = loadError(dir, robotBlock() + "description: " + std::string(600, '[') + std::string(600, ']') + "\n");
  EXPECT_NE(msg.find("s.yaml:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed YAML: nested too deeply (500 levels of lists or maps)"), std::string::npos) << msg;
}

// world.dt has a lower bound, checked before anything that divides by it (4.9e-324 blamed
// JointSensingDef.rate; issue 18)
TEST(ScenarioLoader, TheSmallestPeriodIsBlamedOnWorldDt) {
  TempDir dir;
  for (const char* dt : {"4.9e-324", "1e-300", "9e-6"}) {
    const std::string msg = loadError(dir, robotBlock() + "world:\n  dt: " + dt + "\n");
    EXPECT_NE(msg.find("s.yaml:4:7: world.dt: must be a period in [1e-5, 0.05] s"), std::string::npos) << msg;
  }
}

// the values in force before an event are carried along, not recomputed from every earlier
// event (10,000 events took 12 s to load, issue 18). Each event holds what the ones before it
// set; the load's speed is bench/scenario/scenario_bench's (its complexity fit: N)
TEST(ScenarioLoader, ManyEventsCarryTheValuesInForce) {
  TempDir dir;
  std::string yaml = robotBlock() + "duration: 20\nevents:\n";
  for (int i = 0; i < 10000; ++i) {
    const std::string t = std::to_string(i * 1e-3);
    yaml += i % 2 == 0 ? "  - {t: " + t + ", controller: {kp: {l_knee: " + std::to_string(100 + i % 50) + "}}}\n"
                       : "  - {t: " + t + ", controller: {kp: {r_knee: " + std::to_string(200 + i % 50) +
                             "}}, actuation: {cutoff: " + std::to_string(10 + i % 5) + "}}\n";
  }
  const std::string path = dir.write("events.yaml", yaml);
  const Scenario s = loadScenario(path);
  ASSERT_EQ(s.events.size(), 10000u);
  // the last event keeps what the one before it set
  const ControllerEvent& last = s.events.back();
  EXPECT_DOUBLE_EQ(last.params.at("kp")[s.model->findJoint("l_knee")], 100.0 + 9998 % 50);
  EXPECT_DOUBLE_EQ(last.params.at("kp")[s.model->findJoint("r_knee")], 200.0 + 9999 % 50);
  EXPECT_DOUBLE_EQ(last.actuation.at("cutoff")[0], 10.0 + 9999 % 5);
}

// a list of contact points is capped as the grid is (issue 18: it had no cap), counting both
TEST(ScenarioLoader, ContactPointsAreCapped) {
  TempDir dir;
  std::string points;
  for (int i = 0; i < 10001; ++i) points += "      - {position: [0, 0.6, 1], normal: [0, -1, 0]}\n";
  std::string msg = loadError(dir, robotBlock() + "world:\n  contact_points:\n    points:\n" + points);
  EXPECT_NE(msg.find("s.yaml:6:7: world.contact_points.points: 10001 points: at most 10000 contact points in all"),
            std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "world:\n  contact_points:\n    grid: {along: [-0.4, 0.4, 100], height: [0.7, 1.3, 100]}\n"
                                      "    points:\n      - {position: [0, 0.6, 1], normal: [0, -1, 0]}\n");
  EXPECT_NE(msg.find("world.contact_points.points: 1 points and 10000 from the grid: at most 10000"), std::string::npos)
      << msg;
  const Scenario s = loadScenario(dir.write("ok.yaml", robotBlock() + "world:\n  contact_points:\n    points:\n" +
                                                           points.substr(points.find('\n') + 1)));
  EXPECT_EQ(s.world.contact_points.size(), 10000u);
}

// a spreadsheet writes a UTF-8 byte order mark first; YAML files may carry one too, and the
// CSV reader took it for part of the column 't' (issue 18)
TEST(ScenarioLoader, APushCsvMayStartWithAByteOrderMark) {
  TempDir dir;
  dir.write("p.csv", "\xEF\xBB\xBFt,fx,fy,fz\n0,0,0,0\n0.1,10,0,0\n");
  const Scenario s = loadScenario(dir.write("s.yaml", "\xEF\xBB\xBF" + robotBlock() +
                                                      "pushes:\n  - {link: chest, start: 1, profile: recorded, file: p.csv}\n"));
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].recorded.t.size(), 2u);
}

// a YAML file larger than the cap is refused before it is read (/dev/zero was read until
// memory ran out; issue 18)
TEST(ScenarioLoader, AnOversizedYamlFileIsRefused) {
  TempDir dir;
  const std::string path = dir.write("big.yaml", robotBlock());
  std::filesystem::resize_file(path, (16u << 20) + 1);  // sparse: nothing is written
  try {
    loadScenario(path);
    FAIL() << "an oversized file loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("big.yaml: 16777217 bytes, too large for a YAML file (16 MiB at most)"),
              std::string::npos) << e.what();
  }
}

// values that overflow the dynamics are errors at their key (issue 18: a 1e308 kg payload
// was a NaN balance residual blamed on the controller), and a huge normal is a direction
TEST(ScenarioLoader, PayloadsAndNormalsThatWouldOverflowAreErrors) {
  TempDir dir;
  std::string msg = loadError(dir, robotBlock() + "  payloads:\n    - {link: chest, mass: 1e308}\n");
  EXPECT_NE(msg.find("s.yaml:4:27: robot.payloads[0].mass: must be in (0, 1000] kg"), std::string::npos) << msg;
  msg = loadError(dir, robotBlock() + "  payloads:\n    - {link: chest, mass: 10, position: [1e200, 0, 0]}\n");
  EXPECT_NE(msg.find("robot.payloads[0].position: must lie within 10 m of the link frame"), std::string::npos) << msg;
  const Scenario s = loadScenario(dir.write(
      "ok.yaml", robotBlock() + "world:\n  contact_points:\n    points:\n      - {position: [0, 0.6, 1], normal: [1e308, -1e308, 0]}\n"));
  ASSERT_EQ(s.world.contact_points.size(), 1u);
  EXPECT_NEAR(s.world.contact_points[0].normal_W.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.world.contact_points[0].normal_W.y(), -std::sqrt(0.5), 1e-12);
}

// an event that changes the loop or the sensing brings that choice's defaults, as the same keys
// do at load (issue 18: `sensing: robot` in an event kept the ideal sensing's values and changed
// nothing; `loop: eq2_1` kept eq2_2's); a key set before keeps its value
TEST(ScenarioLoader, AnEventsLoopOrSensingBringsItsDefaults) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write(
      "s.yaml", robotBlock() + "actuation: {loop: eq2_2, crossover: 500}\nevents:\n"
                               "  - {t: 1, actuation: {sensing: robot}}\n  - {t: 2, actuation: {loop: eq2_1}}\n"));
  const Scenario robot = loadScenario(dir.write(
      "robot.yaml", robotBlock() + "actuation: {loop: eq2_2, crossover: 500, sensing: robot}\n"));
  const Scenario eq21 = loadScenario(dir.write(
      "eq21.yaml", robotBlock() + "actuation: {loop: eq2_1, crossover: 500, sensing: robot}\n"));
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].actuation, robot.actuation.params);
  EXPECT_GT(s.events[0].actuation.at("position_noise")[0], 0.0);
  EXPECT_EQ(s.events[1].actuation, eq21.actuation.params);
  EXPECT_DOUBLE_EQ(s.events[1].actuation.at("inner_rate")[0], 1000.0);  // the eq. 2.1 loop's
  EXPECT_DOUBLE_EQ(s.events[1].actuation.at("crossover")[0], 500.0);    // set at load, kept
}

}  // namespace
}  // namespace pushsim::engine
