// Speed of the footstep MPC (control/walking/footstep_mpc.hpp), N = 16 samples of 0.1 s, room
// for 2 previewed steps, slack on every sample: 2 (16 + 2) + 2 x 16 = 68 variables and
// 4 x 16 + 5 x 2 + 5 = 79 inequality rows. Goals: median <= 50 us, worst <= 200 us per solve.
// Each solve is timed on its own inside a walk on the MPC's model (tests' MpcWalker: 0.2 m/s
// forward beside a wall, a step frozen 0.2 s before its touchdown, N_D = 3, and a 0.4 m/s
// sideways push every 3.3 s that needs slack), so the median and the worst cover every phase
// of the gait, one and two previewed steps, and solves with and without slack.
// - warm: each solve starts from the last active set, its ZMP rows moved back one sample;
// - cold: the same walk, every solve from the empty active set;
// - qp_only: the QP of each warm solve solved again cold on its own (what the QP costs
//   without building the problem), for the profile in docs/mpc.md.
// Counters: median, 99th percentile and worst solve [us], mean QP iterations, the share of
// solves with slack above 1 mm.
// Run: build/bench/walking/footstep_mpc_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "control/walking/footstep_mpc.hpp"
#include "tests/control/walking/footstep_mpc_test_support.hpp"

namespace pushsim::control {
namespace {

enum class Mode { Warm, Cold, QpOnly };

void BM_FootstepMpcWalk(benchmark::State& state, Mode mode) {
  const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  const int ticks = 330;  // 33 s, 30 steps, 10 pushes
  std::vector<double> us;
  us.reserve(ticks);
  double iterations = 0.0, with_slack = 0.0, solves = 0.0;
  QpWorkspace qp_ws = makeQpWorkspace({mpc.n_variables, 0, mpc.n_inequalities});
  QpResult qp_r = makeQpResult({mpc.n_variables, 0, mpc.n_inequalities});
  for (auto _ : state) {
    testing::MpcWalker w(mpc, SolePose2{{0.0, 0.1}, 0.0}, SolePose2{{0.0, -0.1}, 0.0},
                         Eigen::Vector2d::Zero(), 0.5);
    w.in.v_WComRef << 0.2, 0.0;
    w.in.wall = WallLine{{0.0, 0.7}, {0.0, -1.0}};
    w.freeze_before = 0.2;
    us.clear();
    for (int k = 0; k < ticks; ++k) {
      w.prepare();
      w.in.fixed_slack_samples = 3;
      w.in.warm_start = mode != Mode::Cold;
      if (k % 33 == 20) w.in.x0_W(1, 1) += 0.4;
      const auto t0 = std::chrono::steady_clock::now();
      solveFootstepMpc(mpc, w.in, w.ws, w.res);
      const auto t1 = std::chrono::steady_clock::now();
      if (mode == Mode::QpOnly) {
        const auto q0 = std::chrono::steady_clock::now();
        solveQp(w.ws.qp, mpc.def.qp, qp_ws, qp_r);
        const auto q1 = std::chrono::steady_clock::now();
        us.push_back(std::chrono::duration<double, std::micro>(q1 - q0).count());
        iterations += qp_r.iterations;
      } else {
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        iterations += w.res.iterations;
      }
      with_slack += w.res.max_slack > 1e-3;
      solves += 1.0;
      if (w.res.status != FootstepMpcStatus::Optimal) {
        state.SkipWithError("a solve did not end optimal");
        return;
      }
      w.advance();
    }
  }
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) {
    return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))];
  };
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["worst_us"] = us.back();
  state.counters["iterations"] = iterations / solves;
  state.counters["slack_share"] = with_slack / solves;
}
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, warm, Mode::Warm)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, cold, Mode::Cold)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, qp_only, Mode::QpOnly)->Unit(benchmark::kMillisecond);

// the 1 kHz read of the first period
void BM_FootstepMpcRead(benchmark::State& state) {
  const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  testing::MpcWalker w(mpc, SolePose2{{0.0, 0.1}, 0.0}, SolePose2{{0.0, -0.1}, 0.0},
                       Eigen::Vector2d::Zero(), 0.5);
  w.in.v_WComRef << 0.2, 0.0;
  for (int k = 0; k < 20; ++k) w.tick();
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(footstepMpcReferenceAt(mpc, w.res, 0.001 * i));
    i = i == 99 ? 0 : i + 1;
  }
}
BENCHMARK(BM_FootstepMpcRead)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace pushsim::control

BENCHMARK_MAIN();
