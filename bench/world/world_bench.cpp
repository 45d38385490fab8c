// Speed of the foundation: one Bullet step of the standing humanoid at 1 kHz, and a whole
// headless run (physics, sensing, torque loop, controller, log) as a real-time factor.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/runner/headless_run.hpp"
#include "control/controller/posture_pd.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim {
namespace {

const engine::Scenario& standScenario() {
  static const engine::Scenario s =
      engine::loadScenario(std::string(PUSHSIM_SOURCE_DIR) + "/scenarios/stand.yaml");
  return s;
}

// one physics step (Bullet only) of the humanoid standing on gravity compensation plus a
// joint PD; the PD is computed outside the timed region
void BM_PhysicsStepStanding(benchmark::State& state) {
  engine::Scenario s = standScenario();
  s.world.solver_iterations = static_cast<int>(state.range(0));
  const control::Model& m = *s.model;
  engine::PhysicsWorld world(m, s.world);
  world.setState(s.q0, Eigen::VectorXd::Zero(m.nv));
  control::ControllerContext ctx;
  ctx.model = s.model.get();
  ctx.q_ref = s.q0;
  control::PosturePd pd(ctx, s.controller.params);
  control::Sensors sensors;
  control::Command cmd;
  cmd.tau.resize(m.nj);
  for (auto _ : state) {
    state.PauseTiming();
    world.getState(sensors.q, sensors.v);
    pd.step(sensors, cmd);
    world.setJointTorques(cmd.tau);
    state.ResumeTiming();
    world.step();
  }
  state.counters["contacts"] = static_cast<double>(world.contacts().points.size());
}
BENCHMARK(BM_PhysicsStepStanding)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

// a whole 5 s headless run of scenarios/stand.yaml with its log; reports sim s per wall s
void BM_HeadlessRunStand(benchmark::State& state) {
  engine::Scenario s = standScenario();
  s.duration = 5.0;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "pushsim_bench_headless";
  double rtf = 0.0;
  for (auto _ : state) {
    app::SimLoop loop(s);
    app::RunOptions options;
    options.out_dir = out;
    const app::RunResult r = app::runHeadless(loop, options);
    rtf = r.real_time_factor;
    benchmark::DoNotOptimize(r.sim_time);
  }
  state.counters["real_time_factor"] = rtf;
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_HeadlessRunStand)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace pushsim

BENCHMARK_MAIN();
