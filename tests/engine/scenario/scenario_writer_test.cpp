#include "engine/scenario/scenario_writer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <cmath>
#include <random>

#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

using pushsim::testing::readFile;
using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;
namespace fs = std::filesystem;

// a unit vector that normalisation leaves unchanged, as the GUI makes its push directions
Eigen::Vector3d fixedUnit(const Eigen::Vector3d& d) {
  Eigen::Vector3d u = d.normalized();
  for (int i = 0; i < 64 && u.normalized() != u; ++i) {
    int k = 0;
    u.cwiseAbs().maxCoeff(&k);
    u[k] = std::nextafter(u[k], u.squaredNorm() > 1.0 ? 0.0 : 2.0 * u[k]);
  }
  return u;
}

void expectSameGait(const control::GaitDef& a, const control::GaitDef& b) {
  EXPECT_EQ(a.pattern, b.pattern);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.step_length, b.step_length);
  EXPECT_EQ(a.step_width, b.step_width);
  EXPECT_EQ(a.turn, b.turn);
  EXPECT_EQ(a.turn_radius, b.turn_radius);
  EXPECT_EQ(a.single_support, b.single_support);
  EXPECT_EQ(a.double_support, b.double_support);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.initial_double_support, b.initial_double_support);
  EXPECT_EQ(a.final_double_support, b.final_double_support);
  EXPECT_EQ(a.first_foot, b.first_foot);
  EXPECT_EQ(a.wall_clearance, b.wall_clearance);
  EXPECT_EQ(a.lift, b.lift);
  EXPECT_EQ(a.reach.forward, b.reach.forward);
  EXPECT_EQ(a.reach.width_max, b.reach.width_max);
  ASSERT_EQ(a.list.size(), b.list.size());
  for (std::size_t i = 0; i < a.list.size(); ++i) {
    EXPECT_EQ(a.list[i].side, b.list[i].side);
    EXPECT_EQ(a.list[i].target_Start.p_W, b.list[i].target_Start.p_W);
    EXPECT_EQ(a.list[i].single_support, b.list[i].single_support);
  }
}

// exact equality of everything a run depends on (path and hash name the file, not the run)
void expectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(fs::path(a.urdf_path).lexically_normal(), fs::path(b.urdf_path).lexically_normal());
  EXPECT_EQ(a.posture_name, b.posture_name);
  ASSERT_EQ(a.model->bodies.size(), b.model->bodies.size());
  for (std::size_t i = 0; i < a.model->bodies.size(); ++i) {
    const control::SpatialInertia& x = a.model->bodies[i].inertia;
    const control::SpatialInertia& y = b.model->bodies[i].inertia;
    EXPECT_EQ(x.mass, y.mass) << i;
    EXPECT_EQ(x.p_BCom, y.p_BCom) << i;
    EXPECT_EQ(x.I_Com, y.I_Com) << i;
  }
  EXPECT_EQ(a.q0, b.q0);
  EXPECT_EQ(a.left_support, b.left_support);
  EXPECT_EQ(a.right_support, b.right_support);
  ASSERT_EQ(a.motions.size(), b.motions.size());
  for (std::size_t i = 0; i < a.motions.size(); ++i) {
    EXPECT_EQ(a.motions[i].joint, b.motions[i].joint);
    EXPECT_EQ(a.motions[i].amplitude, b.motions[i].amplitude);
    EXPECT_EQ(a.motions[i].frequency, b.motions[i].frequency);
    EXPECT_EQ(a.motions[i].start, b.motions[i].start);
  }
  const WorldDef& w = a.world;
  const WorldDef& v = b.world;
  EXPECT_EQ(w.dt, v.dt);
  EXPECT_EQ(w.substeps, v.substeps);
  EXPECT_EQ(w.solver_iterations, v.solver_iterations);
  EXPECT_EQ(w.gravity_W, v.gravity_W);
  EXPECT_EQ(w.collision_margin, v.collision_margin);
  EXPECT_EQ(w.ground.friction, v.ground.friction);
  EXPECT_EQ(w.ground.restitution, v.ground.restitution);
  EXPECT_EQ(w.wall.enabled, v.wall.enabled);
  EXPECT_EQ(w.wall.p_WCenter, v.wall.p_WCenter);
  EXPECT_EQ(w.wall.yaw, v.wall.yaw);
  EXPECT_EQ(w.wall.size, v.wall.size);
  EXPECT_EQ(w.wall.friction, v.wall.friction);
  EXPECT_EQ(w.contact_reach_lookahead, v.contact_reach_lookahead);
  ASSERT_EQ(w.contact_points.size(), v.contact_points.size());
  for (std::size_t i = 0; i < w.contact_points.size(); ++i) {
    EXPECT_EQ(w.contact_points[i].p_W, v.contact_points[i].p_W) << i;
    EXPECT_EQ(w.contact_points[i].normal_W, v.contact_points[i].normal_W) << i;
    EXPECT_EQ(w.contact_points[i].friction, v.contact_points[i].friction) << i;
  }
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.seed, b.seed);
  ASSERT_EQ(a.pushes.size(), b.pushes.size());
  for (std::size_t i = 0; i < a.pushes.size(); ++i) {
    const PushDef& p = a.pushes[i];
    const PushDef& q = b.pushes[i];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.link, q.link);
    EXPECT_EQ(p.p_L, q.p_L);
    EXPECT_EQ(p.start, q.start);
    EXPECT_EQ(p.profile, q.profile);
    if (p.profile == PushProfileType::Recorded) {
      EXPECT_EQ(p.scale, q.scale);
      EXPECT_EQ(p.recorded.t, q.recorded.t);
      EXPECT_EQ(p.recorded.f_W, q.recorded.f_W);
      EXPECT_EQ(p.recorded.p_L, q.recorded.p_L);
    } else {
      EXPECT_EQ(p.direction_W, q.direction_W) << p.name;
      EXPECT_EQ(p.force, q.force);
      EXPECT_EQ(p.duration, q.duration);
    }
  }
  ASSERT_EQ(a.faults.size(), b.faults.size());
  for (std::size_t i = 0; i < a.faults.size(); ++i) {
    const FaultDef& f = a.faults[i];
    const FaultDef& g = b.faults[i];
    EXPECT_EQ(f.name, g.name);
    EXPECT_EQ(f.type, g.type);
    EXPECT_EQ(f.start, g.start);
    EXPECT_EQ(f.duration, g.duration);
    EXPECT_EQ(f.joint, g.joint);
    EXPECT_EQ(f.foot, g.foot);
    EXPECT_EQ(f.link, g.link);
    EXPECT_EQ(f.limit, g.limit);
    EXPECT_EQ(f.bias, g.bias);
    EXPECT_EQ(f.std_q, g.std_q);
    EXPECT_EQ(f.std_v, g.std_v);
    EXPECT_EQ(f.friction, g.friction);
    EXPECT_EQ(f.mass, g.mass);
    if (f.type == FaultType::SensorNoise) {
      EXPECT_EQ(f.seed, g.seed);
    }
  }
  EXPECT_EQ(a.controller.type, b.controller.type);
  EXPECT_EQ(a.controller.params, b.controller.params);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].t, b.events[i].t);
    EXPECT_EQ(a.events[i].params, b.events[i].params);
    EXPECT_EQ(a.events[i].actuation, b.events[i].actuation);
    EXPECT_EQ(a.events[i].stop_walking, b.events[i].stop_walking);
    ASSERT_EQ(a.events[i].gait.has_value(), b.events[i].gait.has_value()) << i;
    if (a.events[i].gait) expectSameGait(*a.events[i].gait, *b.events[i].gait);
  }
  EXPECT_EQ(a.actuation.params, b.actuation.params);
  EXPECT_EQ(a.actuation.seed, b.actuation.seed);
  const control::TorqueLoopDef& t = a.actuation.torque_loop;
  const control::TorqueLoopDef& u = b.actuation.torque_loop;
  EXPECT_EQ(t.source, u.source);
  EXPECT_EQ(t.inner_rate, u.inner_rate);
  EXPECT_EQ(t.delay_steps, u.delay_steps);
  EXPECT_EQ(t.kp, u.kp);
  EXPECT_EQ(t.ki, u.ki);
  EXPECT_EQ(t.k_vc, u.k_vc);
  EXPECT_EQ(t.bias, u.bias);
  EXPECT_EQ(t.time_constant, u.time_constant);
  EXPECT_EQ(t.piston_gain, u.piston_gain);
  EXPECT_EQ(t.valve_offset, u.valve_offset);
  const control::JointSensingDef& js = a.actuation.joint_sensing;
  const control::JointSensingDef& ks = b.actuation.joint_sensing;
  EXPECT_EQ(js.position_noise_std, ks.position_noise_std);
  EXPECT_EQ(js.velocity_noise_std, ks.velocity_noise_std);
  EXPECT_EQ(js.velocity_source, ks.velocity_source);
  EXPECT_EQ(js.filter_position, ks.filter_position);
  EXPECT_EQ(js.filter_velocity, ks.filter_velocity);
  EXPECT_EQ(js.cutoff, ks.cutoff);
  EXPECT_EQ(js.seed, ks.seed);
  EXPECT_EQ(js.rate, ks.rate);
  EXPECT_EQ(a.fall.min_base_height, b.fall.min_base_height);
  EXPECT_EQ(a.fall.continue_after, b.fall.continue_after);
  EXPECT_EQ(a.output.log, b.output.log);
  EXPECT_EQ(a.output.log_every, b.output.log_every);
  EXPECT_EQ(a.camera.preset, b.camera.preset);
  EXPECT_EQ(a.camera.p_WTarget, b.camera.p_WTarget);
  EXPECT_EQ(a.camera.yaw_deg, b.camera.yaw_deg);
  EXPECT_EQ(a.camera.pitch_deg, b.camera.pitch_deg);
  EXPECT_EQ(a.camera.distance, b.camera.distance);
  EXPECT_EQ(a.camera.fovy_deg, b.camera.fovy_deg);
}

Scenario roundTrip(const Scenario& s, const fs::path& path) {
  writeScenario(s, path);
  return loadScenario(path.string());
}

TEST(ScenarioWriter, EveryShippedScenarioReadsBackEqual) {
  const TempDir dir;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(sourcePath("scenarios"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = loadScenario(entry.path().string());
    expectSameScenario(s, roundTrip(s, dir.path() / entry.path().filename()));
    ++count;
  }
  EXPECT_GE(count, 3);
}

// a scenario that uses every section, written in the forms the writer does not produce
// (globs, grids, defaults) so that the written file is a different text for the same data
std::string richYaml() {
  const std::string assets = sourcePath("assets/humanoid/");
  return "name: rich\ndescription: \"quotes \\\" and\\\\ backslashes\"\n"
         "robot:\n  urdf: " + assets + "humanoid.urdf\n  postures: " + assets + "postures.yaml\n"
         "  posture: stand\n  joints: {l_knee: 0.41, r_knee: 0.4000000000000001}\n"
         "  base_position: [0.01, 0.0, 0.93]\n"
         "  payloads:\n    - {link: chest, mass: 10.0, position: [0, 0, 0.3]}\n"
         "    - {link: l_hand, mass: 0.7}\n"
         "world:\n  dt: 0.002\n  substeps: 2\n  solver_iterations: 20\n  gravity: [0, 0, -9.8]\n"
         "  collision_margin: 0.002\n  ground: {friction: 0.9, restitution: 0.1}\n"
         "  wall: {position: [0.1, 0.7, 1.0], yaw: 0.3, size: [3.0, 0.1, 2.0], friction: 0.7}\n"
         "  contact_points:\n    grid: {along: [-0.4, 0.4, 3], height: [0.7, 1.3, 3]}\n    lookahead: 0.35\n"
         "    points:\n      - {position: [0.3, 0.5, 1.0], normal: [0.1, -1.0, 0.05]}\n"
         "duration: 2.5\nseed: 18446744073709551615\n"
         "pushes:\n"
         "  - {link: chest, start: 0.5, direction: [1, 1, 0.3], force: 100, duration: 0.1}\n"
         "  - {name: kick, link: pelvis, point: [0, 0, 0.1], start: 1.0, profile: half_sine,\n"
         "     direction: [-0.3, 0.2, 0], force: 80, duration: 0.05}\n"
         "  - {name: rec, link: chest, start: 1.5, profile: recorded, file: " +
         sourcePath("scenarios/data/torso_impact.csv") + ", scale: 0.5}\n"
         "faults:\n  - {name: knee, type: torque_limit, joint: r_knee, limit: 12.5, start: 0.7, duration: 0.3}\n"
         "  - {type: sensor_noise, joint: l_knee, std_q: 0.001, std_v: 0.02, start: 0.1}\n"
         "  - {name: ice, type: friction, foot: right, friction: 0.05, start: 1}\n"
         "  - {name: bag, type: payload, link: chest, mass: 2.5, start: 1.1, duration: 0.5}\n"
         "  - {name: fsr, type: foot_sensor_zero, foot: left, start: 0.4}\n"
         "motions:\n  - {joint: torso_fe, amplitude: 0.1, frequency: 0.8, start: 1.0}\n"
         "controller:\n  type: pd_posture\n  kp: {\"*\": 300, \"*_knee\": 800}\n  kd: 12\n"
         "  left_load_share: 0.6\n"
         "events:\n  - {t: 1.2, controller: {kd: {\"l_*\": 20}}}\n"
         "  - {t: 1.2, controller: {gravity_compensation: 0.5}}\n"
         "  - {t: 1.5, actuation: {loop: eq2_2, crossover: 700}}\n"
         "  - {t: 2.0, controller: {}}\n"
         "actuation:\n  loop: eq2_1\n  time_constant: 0.004\n  piston_gain: 12\n  sensing: robot\n"
         "  velocity: measured\n  velocity_noise: 0.01\n  filter_velocity: false\n  cutoff: 30\n"
         "fall: {min_base_height: 0.5, continue_after: 0.25}\n"
         "output: {log_every: 3}\n"
         "camera: {preset: follow, yaw: -80, pitch: 10.5, distance: 2.5, fov: 50}\n";
}

TEST(ScenarioWriter, EverySectionReadsBackEqual) {
  const TempDir dir;
  const Scenario s = loadScenario(dir.write("rich.yaml", richYaml()));
  ASSERT_EQ(s.world.contact_points.size(), 10u);
  ASSERT_EQ(s.events.size(), 4u);
  expectSameScenario(s, roundTrip(s, dir.path() / "out" / "rich_copy.yaml"));
}

TEST(ScenarioWriter, WritesChangedJointsOfEventsAndRelativePaths) {
  const TempDir dir;
  const Scenario s = loadScenario(dir.write("rich.yaml", richYaml()));
  std::vector<WrittenFile> extra;
  const std::string yaml = scenarioYaml(s, sourcePath("scenarios"), "rich", extra);
  EXPECT_TRUE(extra.empty());
  EXPECT_NE(yaml.find("urdf: \"../assets/humanoid/humanoid.urdf\""), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("file: \"data/torso_impact.csv\""), std::string::npos) << yaml;
  // the first event changes kd of the left joints only
  const std::size_t kd = yaml.find("      kd: {");
  ASSERT_NE(kd, std::string::npos) << yaml;
  const std::string line = yaml.substr(kd, yaml.find('\n', kd) - kd);
  EXPECT_NE(line.find("\"l_knee\": 20"), std::string::npos) << line;
  EXPECT_EQ(line.find("\"r_"), std::string::npos) << line;
  EXPECT_EQ(line.find("\"*\""), std::string::npos) << line;
  EXPECT_NE(yaml.find("controller: {}"), std::string::npos) << yaml;
}

TEST(ScenarioWriter, LiveChangesAndProfilesWithoutSourceAreWritten) {
  const TempDir dir;
  Scenario s = loadScenario(sourcePath("scenarios/wall_push.yaml"));
  // what the GUI appends: pushes in arbitrary directions and complete parameter snapshots
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 200; ++i) {
    PushDef p;
    p.name = "live" + std::to_string(i);
    p.link = i % 2 ? "chest" : "l_forearm";
    p.p_L = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * 0.05;
    p.direction_W = fixedUnit(Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)));
    ASSERT_EQ(p.direction_W.normalized(), p.direction_W);
    p.force = std::abs(gauss(rng)) * 100.0 + 1.0 / 3.0;
    p.duration = 0.1 + 1e-3 * i / 7.0;
    p.start = 1.0 + i * 0.01;
    s.pushes.push_back(p);
  }
  PushDef recorded;
  recorded.name = "drawn";
  recorded.link = "chest";
  recorded.start = 2.0;
  recorded.profile = PushProfileType::Recorded;
  recorded.scale = 2.0;
  recorded.recorded.t = {0.0, 0.01, 0.035};
  recorded.recorded.f_W = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0 / 3.0, 50, 0),
                           Eigen::Vector3d::Zero()};
  s.pushes.push_back(recorded);
  ControllerEvent e{0.7000000000000001, s.controller.params, {}, {}, false};
  // two per-joint parameters of whatever controller the scenario uses
  std::vector<std::string> per_joint;
  for (const auto& [key, value] : s.controller.params) {
    if (value.size() == s.model->nj) per_joint.push_back(key);
  }
  ASSERT_GE(per_joint.size(), 2u);
  e.params[per_joint[1]] *= 1.1;
  s.events.push_back(e);
  ControllerEvent torque_loop{1.0, {}, s.actuation.params, {}, false};
  torque_loop.actuation["loop"][0] = 2.0;  // eq2_2
  torque_loop.actuation["crossover"][0] = 650.0;
  torque_loop.actuation["filter_velocity"][0] = 0.0;
  s.events.push_back(torque_loop);
  e.t = 1.3;
  e.params[per_joint[0]][3] = 1234.5;
  s.events.push_back(e);
  s.duration = 3.2170000000000001;

  const fs::path path = dir.path() / "session.yaml";
  const Scenario back = roundTrip(s, path);
  expectSameScenario(s, back);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "session.push201.csv"));
  // written twice, the same bytes
  const std::string first = readFile(path.string());
  writeScenario(back, dir.path() / "session.yaml");
  EXPECT_EQ(readFile(path.string()), first);
}

// the GUI's gait panel records walks changed on the way: a new gait (any pattern, with the
// keys of the gait section) and a stop, read back equal
TEST(ScenarioWriter, GaitChangesAndStopsReadBackEqual) {
  const TempDir dir;
  Scenario s = loadScenario(sourcePath("scenarios/walk_in_place.yaml"));
  ControllerEvent faster;
  faster.t = 2.0000000000000004;
  faster.gait = *s.gait;
  faster.gait->single_support = 0.7999999999999999;
  faster.gait->steps = 6;
  s.events.push_back(faster);
  ControllerEvent forward;
  forward.t = 5.5;
  forward.gait = control::defaultGaitDef();
  forward.gait->pattern = control::GaitPattern::Forward;
  forward.gait->distance = 0.6;
  forward.gait->step_length = 0.15;
  forward.gait->step_width = 0.21;
  s.events.push_back(forward);
  ControllerEvent shift;  // the weight from foot to foot, the feet down
  shift.t = 6.0;
  shift.gait = control::defaultGaitDef();
  shift.gait->lift = false;
  s.events.push_back(shift);
  ControllerEvent stop;
  stop.t = 7.25;
  stop.stop_walking = true;
  s.events.push_back(stop);
  const Scenario back = roundTrip(s, dir.path() / "walk.yaml");
  expectSameScenario(s, back);
  ASSERT_EQ(back.events.size(), 4u);
  EXPECT_TRUE(back.events[0].params.empty());
  EXPECT_TRUE(back.events[3].stop_walking);
  EXPECT_FALSE(back.events[3].gait.has_value());
  EXPECT_EQ(back.events[1].gait->distance, 0.6);
  EXPECT_FALSE(back.events[2].gait->lift);
}

TEST(ScenarioWriter, GaitEventsNeedAWalkingController) {
  const TempDir dir;
  const std::string stand = "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") + "\n";
  auto error = [&](const std::string& yaml) {
    try {
      loadScenario(dir.write("e.yaml", yaml));
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(stand + "events:\n  - {t: 1.0, stop_walking: true}\n").find("does not walk"), std::string::npos);
  EXPECT_NE(error(stand + "events:\n  - {t: 1.0, gait: {pattern: in_place, steps: 2}}\n").find("does not walk"),
            std::string::npos);
  const std::string walk = stand + "controller: {type: walking_lqr}\n";
  EXPECT_NE(error(walk + "events:\n  - {t: 1.0, gait: {pattern: hop}}\n").find("hop"), std::string::npos);
  EXPECT_NE(error(walk + "events:\n  - {t: 1.0, stop_walking: false}\n").find("true or left out"), std::string::npos);
  EXPECT_NE(error(walk + "events:\n  - {t: 1.0, stop_walking: true, gait: {pattern: in_place}}\n").find("not both"),
            std::string::npos);
  EXPECT_EQ(error(walk + "events:\n  - {t: 1.0, stop_walking: true}\n"), "");
}

TEST(ScenarioWriter, WhatHasNoYamlFormIsAnError) {
  const TempDir dir;
  Scenario s = loadScenario(sourcePath("scenarios/stand.yaml"));
  Scenario turned = s;
  turned.q0.segment<4>(3) =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())).coeffs();
  EXPECT_THROW(writeScenario(turned, dir.path() / "a.yaml"), std::invalid_argument);

  Scenario bad_number = s;
  bad_number.world.wall.yaw = std::nan("");
  EXPECT_THROW(writeScenario(bad_number, dir.path() / "b.yaml"), std::invalid_argument);

  // a payload that the source file does not list
  const Scenario heavy = loadScenario(dir.write(
      "heavy.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                        "\n  payloads: [{link: chest, mass: 5}]\n"));
  Scenario stale = heavy;
  stale.path = sourcePath("scenarios/stand.yaml");
  try {
    writeScenario(stale, dir.path() / "c.yaml");
    ADD_FAILURE() << "no error for a model that differs from its source";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("robot"), std::string::npos) << err.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "a.yaml"));
  EXPECT_FALSE(fs::exists(dir.path() / "c.yaml"));
}

}  // namespace
}  // namespace pushsim::engine
