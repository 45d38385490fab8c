// `pushsim pose` as a library (issue 17 item 2): the standing posture it writes for our
// humanoid and for JVRC-1 has its soles flat on the ground and the CoM over their midpoint,
// the other postures of the file stay as they were, and JVRC-1 stands 10 s on it in Bullet.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/runner/headless_run.hpp"
#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "engine/scenario/posture_writer.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "engine/scenario/standing_pose.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::readFile;
using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

// the posture `name` read back from `postures` by the scenario code, checked: both soles at
// z = 0 and level, the CoM over their midpoint
void expectStandsFlat(const engine::StandingPose& pose, const std::string& postures, const std::string& name,
                      double width) {
  const control::Model& model = pose.model;
  const engine::Posture p = engine::loadPosture(postures, name, model);
  EXPECT_TRUE(p.left_support && p.right_support);
  control::Data data(model);
  control::forwardKinematics(model, data, p.q);
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  double y[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    const Eigen::Isometry3d X = control::framePlacement(model, data, model.frameIndex(i == 0 ? "l_sole" : "r_sole"));
    EXPECT_NEAR(X.translation().z(), 0.0, 1e-6) << name << " sole " << i;
    // level: the sole's normal is vertical, and it faces +x
    EXPECT_NEAR((X.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-6) << name << " sole " << i;
    mid += 0.5 * X.translation();
    y[i] = X.translation().y();
  }
  EXPECT_NEAR(y[0] - y[1], width, 1e-6);
  const Eigen::Vector3d com = control::centerOfMass(model, data, p.q);
  EXPECT_NEAR(com.x(), mid.x(), 1e-6) << name;
  EXPECT_NEAR(com.y(), mid.y(), 1e-6) << name;
}

TEST(StandingPose, HumanoidPostureAtAChosenCoMHeightIsFlatAndCentredAndKeepsTheOthers) {
  TempDir dir;
  const std::string original = readFile(sourcePath("assets/humanoid/postures.yaml"));
  const std::string postures = dir.write("postures.yaml", original);
  engine::StandingPoseRequest request;
  request.urdf = sourcePath("assets/humanoid/humanoid.urdf");
  request.postures = postures;
  request.name = "stand_low";
  request.com_height = 0.74;  // 4 cm lower than `stand`
  request.width = 0.24;
  const engine::StandingPose pose = engine::computeStandingPose(request);
  EXPECT_EQ(pose.seed, "stand");
  engine::writePosture(pose.postures, pose.posture, pose.model, pose.comments, false);
  expectStandsFlat(pose, postures, "stand_low", 0.24);
  control::Data data(pose.model);
  EXPECT_NEAR(control::centerOfMass(pose.model, data, engine::loadPosture(postures, "stand_low", pose.model).q).z(),
              0.74, 1e-6);
  // appended: the file's other postures, comments and numbers are the same bytes
  const std::string written = readFile(postures);
  EXPECT_EQ(written.substr(0, original.size()), original);
  for (const char* other : {"stand", "stand_centered", "one_foot_left", "one_foot_right"}) {
    EXPECT_NO_THROW(engine::loadPosture(postures, other, pose.model)) << other;
  }
  // the same name again is refused without replace, and the file is unchanged
  try {
    engine::writePosture(pose.postures, pose.posture, pose.model, pose.comments, false);
    ADD_FAILURE() << "an existing posture was overwritten";
  } catch (const engine::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(postures + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("postures.stand_low: a posture of this name exists already"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(readFile(postures), written);
}

TEST(StandingPose, ReplacingAPostureKeepsTheOnesAfterIt) {
  TempDir dir;
  const std::string postures = dir.write("postures.yaml", readFile(sourcePath("assets/humanoid/postures.yaml")));
  engine::StandingPoseRequest request;
  request.urdf = sourcePath("assets/humanoid/humanoid.urdf");
  request.postures = postures;
  request.name = "stand";  // the file's first posture
  request.com_height = 0.76;
  const engine::StandingPose pose = engine::computeStandingPose(request);
  EXPECT_THROW(engine::writePosture(pose.postures, pose.posture, pose.model, pose.comments, false),
               engine::ScenarioError);
  engine::writePosture(pose.postures, pose.posture, pose.model, pose.comments, true);
  control::Data data(pose.model);
  EXPECT_NEAR(control::centerOfMass(pose.model, data, engine::loadPosture(postures, "stand", pose.model).q).z(),
              0.76, 1e-6);
  // the seed's width is kept: `stand` has its soles 0.2 m apart
  expectStandsFlat(pose, postures, "stand", 0.2);
  const engine::Posture centred = engine::loadPosture(postures, "stand_centered", pose.model);
  const engine::Posture shipped =
      engine::loadPosture(sourcePath("assets/humanoid/postures.yaml"), "stand_centered", pose.model);
  EXPECT_EQ(centred.q, shipped.q);
}

// JVRC-1 from the zero configuration (no seed posture: every joint at 0 rad, the knees
// straight), by its knee bend; then standing 10 s on it under both controllers
engine::StandingPose jvrc1Pose(const std::string& postures) {
  engine::StandingPoseRequest request;
  request.urdf = sourcePath("assets/jvrc1/urdf/jvrc1.urdf");
  request.postures = postures;
  request.name = "stand_posed";
  request.knee_bend = 0.6;
  request.width = 0.19;
  const engine::StandingPose pose = engine::computeStandingPose(request);
  engine::writePosture(pose.postures, pose.posture, pose.model, pose.comments, false);
  return pose;
}

engine::Scenario jvrc1OnPosture(const std::string& postures, const std::string& controller) {
  const std::string path = sourcePath("scenarios/jvrc1_stand.yaml");
  YAML::Node tree = YAML::LoadFile(path);
  tree["robot"]["postures"] = postures;
  tree["robot"]["posture"] = "stand_posed";
  if (!controller.empty()) tree["controller"] = YAML::Load("{type: " + controller + "}");
  return engine::loadScenarioTree(tree, path);
}

TEST(StandingPose, Jvrc1PostureByKneeBendIsFlatAndCentredAndStandsUnderPdPostureAndLqrMomentum) {
  TempDir dir;
  const std::string postures = (dir.path() / "postures.yaml").string();  // a new file
  const engine::StandingPose pose = jvrc1Pose(postures);
  EXPECT_EQ(pose.seed, "zero");
  ASSERT_EQ(pose.solve.knees.size(), 2u);
  EXPECT_EQ(pose.model.joint_names[static_cast<std::size_t>(pose.solve.knees[0])], "L_KNEE");
  EXPECT_EQ(pose.model.joint_names[static_cast<std::size_t>(pose.solve.knees[1])], "R_KNEE");
  expectStandsFlat(pose, postures, "stand_posed", 0.19);
  const engine::Posture p = engine::loadPosture(postures, "stand_posed", pose.model);
  EXPECT_NEAR(p.q[7 + pose.solve.knees[0]], 0.6, 1e-6);
  EXPECT_NEAR(p.q[7 + pose.solve.knees[1]], 0.6, 1e-6);

  for (const std::string controller : {"", "lqr_momentum"}) {  // "": the scenario's pd_posture
    const engine::Scenario s = jvrc1OnPosture(postures, controller);
    ASSERT_DOUBLE_EQ(s.duration, 10.0);
    SimLoop loop(s);
    RunOptions options;  // nothing written
    const RunResult r = runHeadless(loop, options);
    EXPECT_EQ(r.status, RunStatus::Completed) << controller;
    EXPECT_FALSE(r.fell) << controller;
    EXPECT_LT(r.max_com_deviation, 0.01) << controller;
    EXPECT_LT(loop.maxSoleSlide()[0], 1e-3) << controller;
    EXPECT_LT(loop.maxSoleSlide()[1], 1e-3) << controller;
  }
}

TEST(StandingPose, BadRequestsNameTheOptionOrTheFile) {
  TempDir dir;
  engine::StandingPoseRequest request;
  request.urdf = sourcePath("assets/jvrc1/urdf/jvrc1.urdf");
  request.postures = (dir.path() / "p.yaml").string();
  request.name = "x";
  EXPECT_THROW(engine::computeStandingPose(request), engine::ScenarioError);  // neither target
  request.com_height = 5.0;  // taller than the legs reach
  try {
    engine::computeStandingPose(request);
    ADD_FAILURE() << "a 5 m CoM height was accepted";
  } catch (const engine::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("jvrc1.urdf: pose: no standing posture with CoM height 5.0000 m"),
              std::string::npos)
        << e.what();
  }
  request.com_height = 0.7;
  request.from = "stand";  // the new file has none
  EXPECT_THROW(engine::computeStandingPose(request), engine::ScenarioError);
  // a file that is not a postures file is not written over
  const std::string other = dir.write("other.yaml", "robot: {urdf: x}\n");
  request.from.clear();
  request.postures = other;
  const engine::StandingPose pose = engine::computeStandingPose(request);
  EXPECT_THROW(engine::writePosture(pose.postures, pose.posture, pose.model, pose.comments, false),
               engine::ScenarioError);
  EXPECT_EQ(readFile(other), "robot: {urdf: x}\n");
}

}  // namespace
}  // namespace pushsim::app
