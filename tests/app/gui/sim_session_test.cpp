#include "app/gui/sim_session.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "app/gui/param_tuner.hpp"
#include "app/gui/push_gesture.hpp"
#include "app/runner/headless_run.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::readFile;
using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;
namespace fs = std::filesystem;

// `pushsim run FILE --out DIR`: the same code path as the command line
std::string runSaved(const fs::path& yaml, const fs::path& out) {
  SimLoop loop(engine::loadScenario(yaml.string()));
  RunOptions options;
  options.out_dir = out;
  runHeadless(loop, options);
  return readFile((out / "log.csv").string());
}

// changes prepared on the tuner's thread, applied by the "physics thread" between ticks
class TunedSession {
 public:
  explicit TunedSession(SimSession& s)
      : session_(s), tuner_([this](PreparedChange c) {
          std::lock_guard<std::mutex> lock(mutex_);
          ready_.push_back(std::move(c));
        }) {}

  void request(const control::ParamValues& p) {
    tuner_.request(session_.sharedLoop(), session_.generation(), ++serial_, p);
  }
  // what PhysicsThread does with prepared changes before each tick
  void applyReady() {
    std::vector<PreparedChange> ready;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ready.swap(ready_);
    }
    for (PreparedChange& c : ready) {
      if (c.generation == session_.generation()) session_.applyControllerUpdate(c.serial, c.params, c.update);
    }
  }
  std::uint64_t serial() const { return serial_; }

 private:
  SimSession& session_;
  std::mutex mutex_;
  std::vector<PreparedChange> ready_;
  std::uint64_t serial_ = 0;
  ParamTuner tuner_;
};

TEST(SimSession, AScriptedSessionReplaysFromTheSavedFileToTheSameLogBytes) {
  const TempDir dir;
  const engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_push.yaml"));
  SessionOptions options;
  options.log_dir = dir.path() / "session";
  std::string session_log;
  {
    SimSession session(s, options);
    TunedSession tuned(session);
    const engine::Camera camera = engine::orbitCamera(Eigen::Vector3d(0, 0, 0.75), -35.0, 14.0, 3.2, 40.0);
    PushSettings settings;
    bool waited = false;
    while (session.loop().time() < 2.5 - 1e-9) {
      tuned.applyReady();
      const long k = session.loop().ticks();
      if (k == 300) {
        // a 120 px drag to the left from the chest, as the mouse would make it
        const auto f = dragForce(camera, 720, Eigen::Vector3d(0, 0, 1.1), Eigen::Vector2d(-120, 30),
                                 false, settings);
        ASSERT_TRUE(f);
        session.push({"chest", Eigen::Vector3d(0.05, -0.1, 0.18), *f, 0.08});
      }
      if (k == 600) {
        // wall_push balances with lqr_momentum: a new torque cost means new gains, designed
        // on the tuner's thread while the session goes on
        control::ParamValues p = session.loop().controllerParams();
        p.at("R") *= 1.3;
        tuned.request(p);
      }
      if (k == 900) session.push({"pelvis", Eigen::Vector3d::Zero(), presetDirection(PresetDirection::Left) * 40.0, 0.1});
      if (k == 1500 && !waited) {
        // let the first change land before the next one, as a slider moved twice would
        while (session.appliedSerial() < tuned.serial()) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          tuned.applyReady();
        }
        waited = true;
        control::ParamValues p = session.loop().controllerParams();
        p.at("Q_R_q") *= 0.8;
        p.at("left_load_share")[0] = 0.45;
        tuned.request(p);
      }
      session.tick();
    }
    // the second change must have landed for the test to mean something
    while (session.appliedSerial() < tuned.serial()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      tuned.applyReady();
      session.tick();
    }
    EXPECT_EQ(session.pushesMade(), 2);
    EXPECT_EQ(session.loop().scenario().events.size(), 2u);
    session.saveSession(dir.path() / "saved" / "session.yaml");
    session.commitLog();
    session_log = readFile((options.log_dir / "log.csv").string());
  }
  ASSERT_GT(session_log.size(), 1000u);

  const engine::Scenario saved = engine::loadScenario((dir.path() / "saved" / "session.yaml").string());
  EXPECT_EQ(saved.pushes.size(), 3u);  // the scenario's and the two live ones
  EXPECT_EQ(saved.events.size(), 2u);
  EXPECT_GT(saved.duration, 2.5 - 1e-9);
  EXPECT_EQ(runSaved(dir.path() / "saved" / "session.yaml", dir.path() / "replay"), session_log);
  // and the live changes changed the run
  EXPECT_NE(runSaved(sourcePath("scenarios/wall_push.yaml"), dir.path() / "plain").substr(0, session_log.size() / 2),
            session_log.substr(0, session_log.size() / 2));
}

TEST(SimSession, ScenarioEventsSkippedByALiveChangeAreNotReplayed) {
  const TempDir dir;
  const std::string yaml = dir.write(
      "e.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                    "\nduration: 1.0\nevents:\n  - {t: 0.2, controller: {kd: 15}}\n"
                    "  - {t: 0.6, controller: {kp: {\"*_knee\": 900}}}\n");
  SessionOptions options;
  options.log_dir = dir.path() / "live";
  {
    SimSession session(engine::loadScenario(yaml), options);
    while (session.loop().ticks() < 400) session.tick();
    // at 0.4 s: the event at 0.2 s has acted, the one at 0.6 s is still due
    control::ParamValues p = session.loop().controllerParams();
    EXPECT_DOUBLE_EQ(p.at("kd")[0], 15.0);
    p["left_load_share"][0] = 0.55;
    session.applyControllerUpdate(1, p, session.loop().controller().prepareParams(p));
    while (session.loop().ticks() < 800) session.tick();
    // the live change took the place of what was still due
    EXPECT_DOUBLE_EQ(session.loop().controllerParams().at("kp")[session.loop().model().jointIndex("l_knee")], 300.0);
    const engine::Scenario replay = session.sessionScenario();
    ASSERT_EQ(replay.events.size(), 2u);
    EXPECT_DOUBLE_EQ(replay.events[0].t, 0.2);
    EXPECT_NEAR(replay.events[1].t, 0.4, 1e-12);
    session.saveSession(dir.path() / "s.yaml");
  }
  EXPECT_EQ(runSaved(dir.path() / "s.yaml", dir.path() / "replay"),
            readFile((dir.path() / "live" / "log.csv").string()));
}

TEST(SimSession, ResetStartsANewSessionAndLog) {
  const TempDir dir;
  SessionOptions options;
  options.log_dir = dir.path();
  SimSession session(engine::loadScenario(sourcePath("scenarios/stand.yaml")), options);
  EXPECT_THROW(session.sessionScenario(), std::logic_error);
  for (int i = 0; i < 50; ++i) session.tick();
  EXPECT_EQ(session.push({"chest", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 10, 0), 0.1}), "gui1");
  EXPECT_THROW(session.push({"tail", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 10, 0), 0.1}),
               std::invalid_argument);
  EXPECT_THROW(session.push({"chest", Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.1}),
               std::invalid_argument);
  const std::uint64_t g = session.generation();
  session.reset();
  EXPECT_EQ(session.generation(), g + 1);
  EXPECT_EQ(session.loop().ticks(), 0);
  EXPECT_TRUE(session.loop().scenario().pushes.empty());
  // the first session's log was completed with its 50 rows and a header
  const std::string log = readFile((dir.path() / "log.csv").string());
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 51);
  // a parameter file keeps the scenario and only changes the controller section
  for (int i = 0; i < 5; ++i) session.tick();
  control::ParamValues p = session.loop().controllerParams();
  p["kd"].setConstant(7.0);
  session.applyControllerUpdate(1, p, session.loop().controller().prepareParams(p));
  session.saveParameters(dir.path() / "tuned" / "p.yaml");
  const engine::Scenario tuned = engine::loadScenario((dir.path() / "tuned" / "p.yaml").string());
  EXPECT_TRUE(tuned.events.empty());
  EXPECT_DOUBLE_EQ(tuned.duration, 10.0);
  EXPECT_EQ(tuned.controller.params, p);
}

}  // namespace
}  // namespace pushsim::app
