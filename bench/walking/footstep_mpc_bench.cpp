// Speed of the footstep MPC (control/walking/footstep_mpc.hpp), N = 16 samples of 0.1 s, room
// for 2 previewed steps, slack on every sample: 2 (16 + 2) + 2 x 16 = 68 variables and
// 4 x 16 + 5 x 2 + 5 = 79 inequality rows. Goals: median <= 50 us, worst <= 200 us per solve.
// Each solve is timed on its own inside a walk on the MPC's model (tests' MpcWalker: 0.2 m/s
// forward beside a wall, a step frozen 0.2 s before its touchdown, N_D = 3 until slack is
// needed and then counting down to 0 (the hand reaching the wall), and a 0.4 m/s
// sideways push every 6.6 s, alternately away from the wall and towards it, that needs slack), so the median and the worst cover every phase
// of the gait, one and two previewed steps, and solves with and without slack.
// - warm: each solve starts from the last active set, its ZMP rows moved back one sample;
// - cold: the same walk, every solve from the empty active set;
// - qp_only: the QP of each warm solve solved again cold with solveQp (factorizing the whole
//   68-square H, as the MPC did before it factored one axis block), for the profile in
//   docs/mpc.md;
// - *_unpushed: the same walk without the pushes;
// - *_heading: the pushed walk along a heading of 0.3 rad (the MPC turns it into the heading's
//   frame, where it separates again);
// - *_splayed: the pushed walk with the left feet turned by +0.1 rad and the right by -0.1 rad,
//   where the rows mix the axes and the MPC solves one 68-variable QP instead of two of 34.
// Counters: median, 99th percentile and worst solve [us] in wall-clock time, the same in the
// thread's CPU time (cpu_*: without the time the thread waits for a core, which matters on a
// shared machine), mean QP iterations and active rows, the share of solves with slack above
// 1 mm and the share solved as two axis QPs.
// Run: build/bench/walking/footstep_mpc_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "control/walking/footstep_mpc.hpp"
#include "tests/control/walking/footstep_mpc_test_support.hpp"

namespace pushsim::control {
namespace {

enum class Mode { Warm, Cold, QpOnly };

double threadCpuUs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

double quantile(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void BM_FootstepMpcWalk(benchmark::State& state, Mode mode, double push, double heading,
                        double splay) {
  const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  const int ticks = 330;  // 33 s, 30 steps, 5 pushes
  std::vector<double> us, cpu_us;
  us.reserve(ticks);
  cpu_us.reserve(ticks);
  double iterations = 0.0, with_slack = 0.0, solves = 0.0, active = 0.0, separated = 0.0;
  QpWorkspace qp_ws = makeQpWorkspace({mpc.n_variables, 0, mpc.n_inequalities});
  QpResult qp_r = makeQpResult({mpc.n_variables, 0, mpc.n_inequalities});
  for (auto _ : state) {
    // the walk along the heading (solved in the heading's frame, as two axis QPs), its feet
    // splayed by +-splay (the yaws differ: one QP)
    const Eigen::Rotation2Dd R(heading);
    testing::MpcWalker w(mpc, SolePose2{R * Eigen::Vector2d(0.0, 0.1), heading + splay},
                         SolePose2{R * Eigen::Vector2d(0.0, -0.1), heading - splay},
                         Eigen::Vector2d::Zero(), 0.5);
    w.heading = heading;
    w.splay = splay;
    w.in.v_WComRef = R * Eigen::Vector2d(0.2, 0.0);
    w.in.wall = WallLine{R * Eigen::Vector2d(0.0, 0.7), R * Eigen::Vector2d(0.0, -1.0)};
    w.freeze_before = 0.2;
    us.clear();
    cpu_us.clear();
    int n_d = 3;
    for (int k = 0; k < ticks; ++k) {
      w.prepare();
      // Algorithm 1's N_D: the hand needs 0.3 s to reach the wall, and once the plan needs
      // slack it reaches, one period less each solve, until it is in contact (N_D = 0); with
      // the slack gone it is 0.3 s away again
      w.in.fixed_slack_samples = n_d;
      w.in.warm_start = mode != Mode::Cold;
      // sideways pushes, alternately away from the wall and towards it
      if (k % 66 == 20) {
        const Eigen::Vector2d dv = R * Eigen::Vector2d(0.0, (k / 66) % 2 == 0 ? -push : push);
        w.in.x0_W.row(1) += dv.transpose();
      }
      const double c0 = threadCpuUs();
      const auto t0 = std::chrono::steady_clock::now();
      solveFootstepMpc(mpc, w.in, w.ws, w.res);
      const auto t1 = std::chrono::steady_clock::now();
      const double c1 = threadCpuUs();
      if (mode == Mode::QpOnly) {
        const double q0 = threadCpuUs();
        const auto s0 = std::chrono::steady_clock::now();
        solveQp(w.ws.qp, mpc.def.qp, qp_ws, qp_r);
        const auto s1 = std::chrono::steady_clock::now();
        const double q1 = threadCpuUs();
        us.push_back(std::chrono::duration<double, std::micro>(s1 - s0).count());
        cpu_us.push_back(q1 - q0);
        iterations += qp_r.iterations;
      } else {
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        cpu_us.push_back(c1 - c0);
        iterations += w.res.iterations;
      }
      with_slack += w.res.max_slack > 1e-3;
      separated += w.res.separated;
      active += w.res.n_active;
      n_d = w.res.max_slack > 1e-3 ? std::max(0, n_d - 1) : 3;
      solves += 1.0;
      if (w.res.status != FootstepMpcStatus::Optimal) {
        state.SkipWithError("a solve did not end optimal");
        return;
      }
      w.advance();
    }
  }
  state.counters["median_us"] = quantile(us, 0.5);
  state.counters["p99_us"] = quantile(us, 0.99);
  state.counters["worst_us"] = quantile(us, 1.0);
  state.counters["cpu_median_us"] = quantile(cpu_us, 0.5);
  state.counters["cpu_p99_us"] = quantile(cpu_us, 0.99);
  state.counters["cpu_worst_us"] = quantile(cpu_us, 1.0);
  state.counters["iterations"] = iterations / solves;
  state.counters["slack_share"] = with_slack / solves;
  state.counters["active_rows"] = active / solves;
  state.counters["separated_share"] = separated / solves;
}
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, warm, Mode::Warm, 0.4, 0.0, 0.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, cold, Mode::Cold, 0.4, 0.0, 0.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, qp_only, Mode::QpOnly, 0.4, 0.0, 0.0)
    ->Unit(benchmark::kMillisecond);
// the same walk without the pushes: no slack is needed
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, warm_unpushed, Mode::Warm, 0.0, 0.0, 0.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, cold_unpushed, Mode::Cold, 0.0, 0.0, 0.0)
    ->Unit(benchmark::kMillisecond);
// the pushed walk along a heading of 0.3 rad: solved in the heading's frame
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, warm_heading, Mode::Warm, 0.4, 0.3, 0.0)
    ->Unit(benchmark::kMillisecond);
// the pushed walk with the feet splayed by +-0.1 rad: the rows mix the axes, one QP
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, warm_splayed, Mode::Warm, 0.4, 0.0, 0.1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FootstepMpcWalk, cold_splayed, Mode::Cold, 0.4, 0.0, 0.1)
    ->Unit(benchmark::kMillisecond);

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
