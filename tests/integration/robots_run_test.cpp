// Whole runs of robots other than our humanoid (issue 17): JVRC-1 as shipped, and the test
// biped whose legs have no ankle roll, through the SimLoop the CLI uses.
#include <gtest/gtest.h>

#include <fstream>

#include "app/runner/headless_run.hpp"
#include "app/runner/max_push_search.hpp"
#include "app/runner/walking_metrics.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

RunResult run(SimLoop& loop) {
  RunOptions options;  // no out_dir: nothing written
  return runHeadless(loop, options);
}

TEST(RobotsRun, Jvrc1StandsTenSecondsUnderPdPosture) {
  const engine::Scenario s = engine::loadScenario(sourcePath("scenarios/jvrc1_stand.yaml"));
  ASSERT_DOUBLE_EQ(s.duration, 10.0);
  EXPECT_EQ(s.model->nj, 32);  // 44 joints, the 12 finger joints locked
  EXPECT_EQ(s.world.left_sole_frame, "l_sole");
  SimLoop loop(s);
  const RunResult r = run(loop);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.max_com_deviation, 0.01);
  EXPECT_LT(loop.maxSoleSlide()[0], 1e-3);
  EXPECT_LT(loop.maxSoleSlide()[1], 1e-3);
}

TEST(RobotsRun, Jvrc1StandsTenSecondsUnderLqrMomentum) {
  const std::string path = sourcePath("scenarios/jvrc1_stand.yaml");
  YAML::Node tree = YAML::LoadFile(path);
  tree["controller"] = YAML::Load("{type: lqr_momentum}");
  const engine::Scenario s = engine::loadScenarioTree(tree, path);
  ASSERT_DOUBLE_EQ(s.duration, 10.0);
  SimLoop loop(s);
  const RunResult r = run(loop);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.max_com_deviation, 1e-3);
  EXPECT_LT(loop.maxSoleSlide()[0], 1e-3);
  EXPECT_LT(loop.maxSoleSlide()[1], 1e-3);
}

TEST(RobotsRun, Jvrc1RecoversChestPushesUnderLqrMomentum) {
  const engine::Scenario s = engine::loadScenario(sourcePath("scenarios/jvrc1_lqr_push.yaml"));
  ASSERT_EQ(s.pushes.size(), 2u);
  SimLoop loop(s);
  const RunResult r = run(loop);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_FALSE(r.fell);
  // the pushes moved it, and it came back
  EXPECT_GT(r.max_com_deviation, 0.005);
  EXPECT_LT(r.final_com_deviation, 0.002);
}

// JVRC-1 walks in place under our walking stack, from the posture `pushsim pose` wrote
// (stand_centered): 8 steps in the 10 s, every one landed, no fall, the soles held
TEST(RobotsRun, Jvrc1WalksInPlaceTenSecondsWithoutFalling) {
  const engine::Scenario s = engine::loadScenario(sourcePath("scenarios/jvrc1_walk.yaml"));
  ASSERT_DOUBLE_EQ(s.duration, 10.0);
  ASSERT_EQ(s.walking_plan->steps.size(), 8u);
  SimLoop loop(s);
  while (!loop.finished()) loop.tick();
  EXPECT_FALSE(loop.fall().fell);
  const std::optional<WalkingFigures> f = loop.walkingFigures();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->steps_planned, 8);
  EXPECT_EQ(f->steps_landed, 8);
  EXPECT_EQ(f->missing_touchdowns, 0);
  EXPECT_LT(f->max_landing_error, 0.01);
  EXPECT_LT(f->zmp_rmse_norm, 0.025);
  EXPECT_LT(loop.maxSoleSlide().maxCoeff(), 0.002);
}

// a push that names no link acts on the robot's trunk (robot.yaml `trunk`), not on our
// humanoid's `chest`, which JVRC-1 lacks: maxpush's trials and the seeded random pushes
TEST(RobotsRun, Jvrc1PushesDefaultToItsTrunk) {
  const std::string path = sourcePath("scenarios/jvrc1_stand.yaml");
  const engine::Scenario s = engine::loadScenario(path);
  EXPECT_EQ(s.world.trunk_frame, "WAIST_R_S");
  const MaxPushDef def;  // no link given
  EXPECT_EQ(pushTrialScenario(s, def, 10.0).pushes.back().link, "WAIST_R_S");
  YAML::Node tree = YAML::LoadFile(path);
  tree["random_pushes"] = YAML::Load("{force: 30}");
  const engine::Scenario r = engine::loadScenarioTree(tree, path);
  ASSERT_FALSE(r.pushes.empty());
  for (const engine::PushDef& p : r.pushes) EXPECT_EQ(p.link, "WAIST_R_S") << p.name;
}

// rank 11 of 12 in double support: the design (rank-revealing null space) and the guards
// (the wrench guard off, the CoP clamp on the ankle pitch alone) must still stand it
TEST(RobotsRun, BipedWithoutAnkleRollStandsUnderLqrMomentum) {
  TempDir dir;
  std::ofstream(dir.path() / "biped.yaml")
      << "robot:\n  urdf: " << sourcePath("tests/data/biped5/biped5.urdf")
      << "\nworld:\n  wall: {enabled: false}\nfall: {min_base_height: 0.4}\nduration: 2.0\n"
         "controller:\n  type: lqr_momentum\n";
  const engine::Scenario s = engine::loadScenario((dir.path() / "biped.yaml").string());
  EXPECT_GE(s.controller.params.at("cop_guard")[0], 0.5);
  SimLoop loop(s);
  const RunResult r = run(loop);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.max_com_deviation, 1e-3);
}

}  // namespace
}  // namespace pushsim::app
