#include "app/gui/physics_thread.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

#include "app/gui/plot_signals.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

// the value fn computes on the physics thread, between two ticks
template <class T>
T onPhysics(PhysicsThread& p, std::function<T(SimSession&)> fn) {
  auto promise = std::make_shared<std::promise<T>>();
  std::future<T> result = promise->get_future();
  p.post([promise, fn](SimSession& s) { promise->set_value(fn(s)); });
  return result.get();
}

std::unique_ptr<SimSnapshot> waitSnapshot(PhysicsThread& p, const std::function<bool(const SimSnapshot&)>& until) {
  std::unique_ptr<SimSnapshot> snap;
  for (int i = 0; i < 20000; ++i) {
    if (p.takeSnapshot(snap) && until(*snap)) return snap;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ADD_FAILURE() << "no snapshot met the condition";
  return snap;
}

TEST(PhysicsThread, StepsPausesAndAppliesCommandsBetweenTicks) {
  PhysicsThreadDef def;
  def.start_running = false;
  PhysicsThread physics(engine::loadScenario(sourcePath("scenarios/stand.yaml")), def);
  auto ticks = [&] { return onPhysics<long>(physics, [](SimSession& s) { return s.loop().ticks(); }); };
  EXPECT_EQ(ticks(), 0);
  physics.step(25);
  EXPECT_EQ(ticks(), 25);
  physics.push({"chest", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 30, 0), 0.05});
  physics.step(10);
  EXPECT_EQ(onPhysics<int>(physics, [](SimSession& s) { return s.pushesMade(); }), 1);
  EXPECT_EQ(ticks(), 35);
  const auto snap = waitSnapshot(physics, [](const SimSnapshot& s) { return s.ticks == 35 && !s.running; });
  EXPECT_EQ(snap->pushes_recorded, 1);
  EXPECT_EQ(snap->X_WB.size(), snap->model->bodies.size());
  EXPECT_FALSE(snap->scene.bodies.empty());
  EXPECT_NEAR(snap->t, 0.035, 1e-12);
  // the push acts from 25 ms for 50 ms: its arrow is in the scene
  EXPECT_EQ(snap->scene.push_arrows.size(), 1u);
  EXPECT_TRUE(snap->gains);  // pd_posture: the joint PD's K
  EXPECT_EQ(snap->gains->K.rows(), snap->model->nj);
}

TEST(PhysicsThread, RunsAtTheRequestedSpeedAndAppliesTunedParameters) {
  PhysicsThreadDef def;
  def.speed = 1.0;
  PhysicsThread physics(engine::loadScenario(sourcePath("scenarios/stand.yaml")), def);
  const control::Model& model = *onPhysics<std::shared_ptr<const control::Model>>(
      physics, [](SimSession& s) { return s.scenario().model; });
  physics.setPlotChannels({0, 2, appliedTorqueChannel(model, 3)}, 5.0);
  const auto t0 = std::chrono::steady_clock::now();
  const double s0 = onPhysics<double>(physics, [](SimSession& s) { return s.loop().time(); });
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const double s1 = onPhysics<double>(physics, [](SimSession& s) { return s.loop().time(); });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // real time, within what a busy 2-core machine allows (the catch-up limit drops backlog)
  EXPECT_LT(s1 - s0, 1.05 * wall + 0.01);
  EXPECT_GT(s1 - s0, 0.2 * wall);

  control::ParamValues p = onPhysics<control::ParamValues>(
      physics, [](SimSession& s) { return s.loop().controllerParams(); });
  p["kd"].setConstant(22.0);
  physics.requestParams(p, 5);
  const auto snap = waitSnapshot(physics, [](const SimSnapshot& s) { return s.applied_serial == 5; });
  EXPECT_DOUBLE_EQ(snap->controller_params.at("kd")[0], 22.0);
  EXPECT_EQ(snap->events_recorded, 1);
  ASSERT_EQ(snap->plots.values.size(), 3u);
  EXPECT_GT(snap->plots.t.size(), 10u);
  EXPECT_EQ(snap->plots.values[2].size(), snap->plots.t.size());
  EXPECT_DOUBLE_EQ(snap->gains->K(0, model.nv + 6), 22.0);

  // an actuation change is applied and recorded the same way
  control::ParamValues a = snap->actuation_params;
  a["loop"][0] = 2.0;
  physics.requestActuation(a, 6);
  const auto after = waitSnapshot(physics, [](const SimSnapshot& s) { return s.applied_actuation_serial == 6; });
  EXPECT_DOUBLE_EQ(after->actuation_params.at("loop")[0], 2.0);
  EXPECT_EQ(after->events_recorded, 2);

  physics.reset();
  const auto fresh = waitSnapshot(physics, [&](const SimSnapshot& s) { return s.generation == snap->generation + 1; });
  EXPECT_EQ(fresh->events_recorded, 0);
  physics.open(sourcePath("scenarios/no_such_file.yaml"));
  bool reported = false;
  for (int i = 0; i < 2000 && !reported; ++i) {
    for (const std::string& m : physics.takeMessages()) reported |= m.find("cannot open") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(reported);
}

TEST(PhysicsThread, PausesAtExactlyTheTickOfAPauseAtWhateverTheSpeed) {
  PhysicsThreadDef def;
  def.speed = 0.0;  // as fast as possible: frames could never catch a pause in time
  def.pause_at = 0.137;
  PhysicsThread physics(engine::loadScenario(sourcePath("scenarios/stand.yaml")), def);
  const auto paused = waitSnapshot(physics, [](const SimSnapshot& s) { return !s.running; });
  EXPECT_EQ(paused->ticks, 137);
  EXPECT_NEAR(paused->t, 0.137, 1e-12);

  // a later one, set while running; a time already past pauses at once
  physics.pauseAt(0.3);
  physics.play();
  const auto second = waitSnapshot(physics, [](const SimSnapshot& s) { return !s.running && s.ticks > 137; });
  EXPECT_EQ(second->ticks, 300);
  physics.pauseAt(0.1);
  physics.play();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // unpaused, 100 ms is 1e4 ticks here
  EXPECT_EQ(onPhysics<long>(physics, [](SimSession& s) { return s.loop().ticks(); }), 300);

  // a reset cancels it: the new session's clock starts again at 0
  physics.pauseAt(0.05);
  physics.reset();
  physics.play();
  const auto fresh = waitSnapshot(physics, [&](const SimSnapshot& s) {
    return s.generation == second->generation + 1 && s.ticks > 100;
  });
  EXPECT_TRUE(fresh->running);
}

}  // namespace
}  // namespace pushsim::app
