// Whole runs of shipped scenarios through the same SimLoop the CLI uses.
#include "app/runner/headless_run.hpp"

#include <gtest/gtest.h>

#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::readFile;
using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

TEST(HeadlessRun, StandScenarioStandsTenSecondsWithFeetInPlace) {
  const engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  ASSERT_DOUBLE_EQ(s.duration, 10.0);
  SimLoop loop(s);
  TempDir dir;
  RunOptions options;
  options.out_dir = dir.path();
  const RunResult r = runHeadless(loop, options);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_FALSE(r.fell);
  EXPECT_NEAR(r.sim_time, 10.0, 1e-9);
  EXPECT_LT(loop.maxSoleSlide()[0], 1e-3);
  EXPECT_LT(loop.maxSoleSlide()[1], 1e-3);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "log.csv"));
  EXPECT_NE(readFile((dir.path() / "summary.json").string()).find("\"fell\": false"),
            std::string::npos);
}

TEST(HeadlessRun, SameScenarioAndSeedGiveAByteIdenticalLog) {
  const engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_push.yaml"));
  engine::Scenario shorter = s;
  shorter.duration = 1.5;
  TempDir a, b;
  for (const TempDir* dir : {&a, &b}) {
    SimLoop loop(shorter);
    RunOptions options;
    options.out_dir = dir->path();
    runHeadless(loop, options);
  }
  const std::string log_a = readFile((a.path() / "log.csv").string());
  EXPECT_GT(log_a.size(), 100000u);
  EXPECT_EQ(log_a, readFile((b.path() / "log.csv").string()));
}

TEST(HeadlessRun, LogHasOneRowPerTickAndTheDocumentedColumns) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_push.yaml"));
  s.duration = 0.2;
  s.output.log_every = 2;
  SimLoop loop(s);
  TempDir dir;
  RunOptions options;
  options.out_dir = dir.path();
  runHeadless(loop, options);
  const std::string log = readFile((dir.path() / "log.csv").string());
  const std::string header = log.substr(0, log.find('\n'));
  for (const char* column : {"t,base_x", "com_x", "zmp_x", "cop_l_x", "fz_r", "sole_l_tilt", "sole_r_y", "push_fy",
                             "push_iy", "q_l_knee", "qd_l_knee", "tau_des_l_knee", "tau_l_knee"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 100);
}

TEST(HeadlessRun, PushImpulseIsDeliveredAndLogged) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_push.yaml"));
  s.duration = 1.3;
  ASSERT_EQ(s.pushes.size(), 1u);
  s.pushes[0].profile = engine::PushProfileType::Constant;
  s.pushes[0].force = 50.0;
  s.pushes[0].duration = 0.1;
  SimLoop loop(s);
  runHeadless(loop, RunOptions{});
  EXPECT_NEAR(loop.pushImpulses()[0].y(), 5.0, 1e-9);
  EXPECT_NEAR(loop.record().push_impulse_W.y(), 5.0, 1e-9);
}

}  // namespace
}  // namespace pushsim::app
