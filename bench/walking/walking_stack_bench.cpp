// Speed of the walking_lqr stack (issue 13 goals; issue 14: the MPC planner and the ID-QP
// stabilizer, Arg = variant: 0 preview + LQR, 1 MPC + LQR, 2 preview + ID-QP, 3 MPC + ID-QP):
//   one controller tick (phase, preview, IK, feed-forward, gain selection, LQR, guards):
//     median <= 30 us, worst case reported;
//   the gain library for 3 contact states x 3 poses: <= 100 ms on 2 cores;
//   a whole headless walking run: >= 5x real time.
// The tick is timed inside a real walk: a second controller follows the simulated robot's
// true state and foot forces tick by tick, and each of its steps is timed on its own, so
// the median and the worst tick cover every phase of the gait.
// Run: build/bench/walking/walking_stack_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "app/runner/headless_run.hpp"
#include "control/controller/walking_controller.hpp"
#include "engine/scenario/controller_context.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim {
namespace {

const engine::Scenario& walkInPlace() {
  static const engine::Scenario s =
      engine::loadScenario(std::string(PUSHSIM_SOURCE_DIR) + "/scenarios/walk_in_place.yaml");
  return s;
}

// walk_in_place.yaml with the planner and stabilizer of a variant (header)
engine::Scenario variant(int v) {
  engine::Scenario s = walkInPlace();
  s.controller.params["planner"] = Eigen::VectorXd::Constant(1, (v & 1) ? 1.0 : 0.0);
  s.controller.params["stabilizer"] = Eigen::VectorXd::Constant(1, (v & 2) ? 1.0 : 0.0);
  return s;
}

void setVariantLabel(benchmark::State& state, int v) {
  static const char* names[] = {"preview+lqr", "mpc+lqr", "preview+id_qp", "mpc+id_qp"};
  state.SetLabel(names[v & 3]);
}

// 5 s of walking in place (the start, four lift-offs and touchdowns); counters: the median,
// 99th percentile and worst tick [us]
// (and with the MPC: the median and worst of the ticks that solve it, every 100th)
void BM_WalkingControllerTick(benchmark::State& state) {
  const int v = static_cast<int>(state.range(0));
  setVariantLabel(state, v);
  engine::Scenario s = variant(v);
  s.duration = 5.0;
  s.output.log = false;
  std::vector<double> tick_us, solve_us;
  for (auto _ : state) {
    state.PauseTiming();
    app::SimLoop loop(s);
    control::WalkingController shadow(engine::controllerContext(s), s.controller.params);
    control::Sensors sensors;
    control::Command cmd;
    cmd.tau.resize(s.model->nj);
    tick_us.clear();
    solve_us.clear();
    tick_us.reserve(static_cast<std::size_t>(s.duration / s.world.dt) + 1);
    solve_us.reserve(tick_us.capacity() / 100 + 1);
    long tick = 0;
    while (!loop.finished()) {
      sensors.t = loop.time();
      sensors.q = loop.record().q;
      sensors.v = loop.record().v;
      sensors.left_foot_normal_force = loop.world().contacts().left_foot.normal_force;
      sensors.right_foot_normal_force = loop.world().contacts().right_foot.normal_force;
      state.ResumeTiming();
      const auto t0 = std::chrono::steady_clock::now();
      shadow.step(sensors, cmd);
      const auto t1 = std::chrono::steady_clock::now();
      state.PauseTiming();
      benchmark::DoNotOptimize(cmd.tau.data());
      tick_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      if ((v & 1) && tick % 100 == 0) solve_us.push_back(tick_us.back());
      ++tick;
      loop.tick();
    }
    state.ResumeTiming();
  }
  std::sort(tick_us.begin(), tick_us.end());
  const auto at = [&](double q) { return tick_us[static_cast<std::size_t>(q * static_cast<double>(tick_us.size() - 1))]; };
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["worst_us"] = tick_us.back();
  state.counters["ticks"] = static_cast<double>(tick_us.size());
  if (!solve_us.empty()) {
    std::sort(solve_us.begin(), solve_us.end());
    state.counters["mpc_tick_median_us"] = solve_us[solve_us.size() / 2];
    state.counters["mpc_tick_worst_us"] = solve_us.back();
  }
}
BENCHMARK(BM_WalkingControllerTick)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

// the whole design as the controller's constructor and live tuning run it, with
// poses_per_contact 1, 3, 5 (3, 9, 15 LQR designs) on all the hardware's threads
void BM_WalkingDesign(benchmark::State& state) {
  const engine::Scenario& s = walkInPlace();
  control::ParamValues params = s.controller.params;
  params["poses_per_contact"] = Eigen::VectorXd::Constant(1, static_cast<double>(state.range(0)));
  const control::ControllerContext ctx = engine::controllerContext(s);
  std::size_t sets = 0;
  for (auto _ : state) {
    const auto design = control::makeWalkingDesign(ctx, params);
    sets = design->library->sets.size();
    benchmark::DoNotOptimize(design.get());
  }
  state.counters["gain_sets"] = static_cast<double>(sets);
}
BENCHMARK(BM_WalkingDesign)->Arg(1)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond);

// walk_in_place.yaml whole (15 s: ten steps and the rest after them), no log
void BM_HeadlessWalkInPlace(benchmark::State& state) {
  const int v = static_cast<int>(state.range(0));
  setVariantLabel(state, v);
  engine::Scenario s = variant(v);
  s.output.log = false;
  double rtf = 0.0;
  for (auto _ : state) {
    app::SimLoop loop(s);
    const app::RunResult r = app::runHeadless(loop, app::RunOptions{});
    rtf = r.real_time_factor;
    benchmark::DoNotOptimize(r.sim_time);
  }
  state.counters["real_time_factor"] = rtf;
}
BENCHMARK(BM_HeadlessWalkInPlace)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace pushsim

BENCHMARK_MAIN();
