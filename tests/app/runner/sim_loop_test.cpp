#include "app/runner/sim_loop.hpp"

#include <gtest/gtest.h>

#include "app/runner/tick_log.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;

// every log row of the loop's run, as text
std::string runToText(SimLoop& loop, const std::function<void(SimLoop&)>& before_tick = {}) {
  Eigen::VectorXd row(static_cast<Eigen::Index>(logColumns(loop).size()));
  std::string text;
  while (!loop.finished()) {
    if (before_tick) before_tick(loop);
    loop.tick();
    fillLogRow(loop, row);
    for (Eigen::Index i = 0; i < row.size(); ++i) {
      engine::appendNumber(text, row[i]);
      text += ',';
    }
    text += '\n';
  }
  return text;
}

engine::PushDef sidePush(double start) {
  engine::PushDef p;
  p.name = "live";
  p.link = "chest";
  p.direction_W = Eigen::Vector3d(0, 1, 0);
  p.force = 60.0;
  p.duration = 0.08;
  p.start = start;
  return p;
}

TEST(SimLoop, LivePushesAndParameterChangesReplayExactlyFromTheScenario) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  s.duration = 1.5;
  SimLoop live(s);
  const std::string live_log = runToText(live, [](SimLoop& loop) {
    // at tick 176, where 0.175 + 0.001 is an ulp past 0.176: the replay's push must not act on
    // a sliver of the tick before it
    if (loop.ticks() == 176) loop.addPush(sidePush(loop.time()));
    if (loop.ticks() == 700) {
      control::ParamValues p = loop.controllerParams();
      p["kd"] *= 1.5;
      loop.setControllerParams(p);
    }
  });
  ASSERT_EQ(live.scenario().pushes.size(), 1u);
  ASSERT_EQ(live.scenario().events.size(), 1u);
  EXPECT_NEAR(live.scenario().events[0].t, 0.7, 1e-12);
  EXPECT_NEAR(live.pushImpulses()[0].y(), 60.0 * 0.08, 1e-9);

  SimLoop replay(live.scenario());
  EXPECT_EQ(runToText(replay), live_log);

  // and the change really changed the run
  SimLoop unchanged(s);
  EXPECT_NE(runToText(unchanged), live_log);
}

TEST(SimLoop, LiveActuationChangesReplayExactly) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  s.duration = 0.8;
  SimLoop live(s);
  const std::string live_log = runToText(live, [](SimLoop& loop) {
    if (loop.ticks() == 200) {
      control::ParamValues a = loop.actuationParams();
      a["loop"][0] = 2;     // the eq. 2.2 loop
      a["sensing"][0] = 1;  // the robot's sensing
      a["position_noise"][0] = 2e-4;
      a["filter_position"][0] = 1;
      a["filter_velocity"][0] = 1;
      loop.setActuationParams(a);
    }
  });
  ASSERT_EQ(live.scenario().events.size(), 1u);
  EXPECT_TRUE(live.scenario().events[0].params.empty());
  EXPECT_DOUBLE_EQ(live.actuationParams().at("loop")[0], 2.0);
  SimLoop replay(live.scenario());
  EXPECT_EQ(runToText(replay), live_log);
  control::ParamValues bad = live.actuationParams();
  bad["cutoff"][0] = -1.0;
  EXPECT_THROW(live.setActuationParams(bad), std::invalid_argument);
}

TEST(SimLoop, PushesCannotStartInThePast) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  SimLoop loop(s);
  for (int i = 0; i < 10; ++i) loop.tick();
  EXPECT_THROW(loop.addPush(sidePush(0.0)), std::invalid_argument);
  engine::PushDef bad = sidePush(1.0);
  bad.link = "tail";
  EXPECT_THROW(loop.addPush(bad), std::invalid_argument);
}

TEST(SimLoop, InvalidParametersAreRejectedBeforeAnythingChanges) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  SimLoop loop(s);
  control::ParamValues p = loop.controllerParams();
  p["kp"][0] = -1.0;
  EXPECT_THROW(loop.setControllerParams(p), std::invalid_argument);
  EXPECT_TRUE(loop.scenario().events.empty());
}

TEST(SimLoop, ScenarioEventsApplyAtTheirTick) {
  const pushsim::testing::TempDir dir;
  const std::string yaml = dir.write(
      "e.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                    "\nduration: 0.2\nevents:\n  - {t: 0.1, controller: {kp: {\"*_knee\": 900}}}\n"
                    "  - {t: 0.15, controller: {kd: 12}}\n");
  const engine::Scenario s = engine::loadScenario(yaml);
  ASSERT_EQ(s.events.size(), 2u);
  const int knee = s.model->jointIndex("l_knee");
  // the second event keeps the first one's change
  EXPECT_DOUBLE_EQ(s.events[1].params.at("kp")[knee], 900.0);
  EXPECT_DOUBLE_EQ(s.events[1].params.at("kd")[0], 12.0);
  SimLoop loop(s);
  while (loop.ticks() < 100) loop.tick();
  EXPECT_DOUBLE_EQ(loop.controllerParams().at("kp")[knee], 300.0);
  loop.tick();
  EXPECT_DOUBLE_EQ(loop.controllerParams().at("kp")[knee], 900.0);
}

// the reason is shown by the GUI and written to summary.json: the threshold reads as it was
// given, not as std::to_string's "0.950000"
TEST(SimLoop, AFallsReasonPrintsTheThresholdAsGiven) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  s.duration = 0.1;
  s.fall.min_base_height = 0.95;  // above the standing base: a "fall" at the first tick
  SimLoop loop(s);
  ASSERT_LT(loop.record().q[2], 0.95);
  loop.tick();
  ASSERT_TRUE(loop.fall().fell);
  EXPECT_EQ(loop.fall().reason, "base below 0.95 m");
}

// pushed hard into the wall, the robot is caught by its arm: that is a fall (the hands alone
// may touch the wall), unless the scenario says otherwise
TEST(SimLoop, AnArmCaughtOnTheWallIsAFall) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_push.yaml"));
  s.duration = 2.0;
  s.fall.continue_after = 0.0;
  s.output.log = false;
  s.pushes[0].force = 600.0;  // peak of the half sine [N]
  {
    SimLoop loop(s);
    while (!loop.finished()) loop.tick();
    ASSERT_TRUE(loop.fall().fell);
    EXPECT_NE(loop.fall().reason.find("touched the wall"), std::string::npos) << loop.fall().reason;
    EXPECT_EQ(loop.fall().reason.find("hand"), std::string::npos) << loop.fall().reason;
  }
  s.fall.wall_contact = false;
  SimLoop loop(s);
  while (!loop.finished()) loop.tick();
  EXPECT_EQ(loop.fall().reason.find("touched the wall"), std::string::npos) << loop.fall().reason;
}

}  // namespace
}  // namespace pushsim::app
