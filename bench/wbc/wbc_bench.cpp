// Speed of the whole-body inverse-dynamics QP (control/wbc/id_qp.hpp) on one core, for the
// 31-joint humanoid (nv = 37; the robot of scenarios/walk_in_place.yaml) with the CoM, swing
// sole, base, torso (chest) and posture tasks on. Goal (issue 14): median <= 100 us per solve.
//
// Each benchmark cycles through a recorded sequence of ticks: the posture swaying its joints
// (so M, h and the Jacobians change every tick), velocities with the standing soles at rest,
// and a sideways CoM acceleration reference large enough that the CoP rows switch on and off
// over the cycle (the active set changes, as when the robot is pushed or shifts its weight).
// - BM_IdQpSolve: one solveIdQp per tick, warm (the last tick's active set) or cold (reset
//   before each tick). Besides the mean, the per-solve median, 99th percentile and worst
//   (p50_us, p99_us, max_us, from steady_clock around each call), the worst tick of the
//   sequence by its fastest solve over all passes (worst_tick_us: the cost of the hardest
//   tick without the preemptions of a shared machine), and the mean and largest QP iterations.
// - BM_IdQpModelTerms: the model part of a solve alone (computeAllTerms, both sole Jacobians
//   and drifts, the torso Jacobian and drift).
// - BM_IdQpQpOnly: the dense QP alone on the problems the solve assembled, warm (from the
//   previous tick's active set) or cold. Solve - model - QP = assembly of the rows and H.
// Run: build/bench/wbc/wbc_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "control/wbc/id_qp.hpp"
#include "tests/control/wbc/id_qp_test_support.hpp"

namespace pushsim::control {
namespace {

constexpr int kTicks = 200;     // the recorded sequence, 1 kHz ticks
constexpr double kDt = 0.001;   // [s]
constexpr double kSwayHz = 5.0; // [Hz]: one sway cycle is the whole sequence (0.2 s)
constexpr double kPi = 3.14159265358979323846;

struct Tick {
  Eigen::VectorXd q, v;
  IdQpReferences refs;
};

struct Sequence {
  SupportState support = SupportState::Double;
  std::vector<Tick> ticks;
};

testing::IdQpFixture& fixture() {
  static testing::IdQpFixture f;
  return f;
}

Sequence makeSequence(SupportState support) {
  testing::IdQpFixture& f = fixture();
  const Model& m = f.model;
  Sequence seq;
  seq.support = support;
  const Eigen::VectorXd q0 = f.posture(support == SupportState::Double ? "stand_centered" : "one_foot_left");
  // double support: +-2 m/s^2 sideways puts the ZMP 0.16 m out (beyond the sole centres);
  // on one foot +-1 m/s^2 would put it 0.08 m out, past the sole's side edges
  const double a_amp = support == SupportState::Double ? 2.0 : 1.0;
  for (int k = 0; k < kTicks; ++k) {
    const double t = k * kDt;
    const double w = 2.0 * kPi * kSwayHz;
    Tick tick;
    tick.q = q0;
    for (int j = 0; j < m.nj; ++j) tick.q[7 + j] += 0.01 * std::sin(w * t + 0.7 * j);
    tick.v = testing::restingSoleVelocity(m, f.idm, tick.q, support, 100u + static_cast<unsigned>(k), 0.2);
    tick.refs = holdReferences(m, f.idm, q0);
    tick.refs.targets.a_WCom = Eigen::Vector3d(0.0, a_amp * std::sin(w * t), 0.0);
    tick.refs.targets.X_WSole[1].translation().z() += 0.03;  // the swing sole lifts (one foot)
    seq.ticks.push_back(std::move(tick));
  }
  return seq;
}

const Sequence& sequence(SupportState support) {
  static const Sequence both = makeSequence(SupportState::Double);
  static const Sequence left = makeSequence(SupportState::Left);
  return support == SupportState::Double ? both : left;
}

double percentile(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  const size_t i = std::min(x.size() - 1, static_cast<size_t>(p * static_cast<double>(x.size())));
  return x[i];
}

void BM_IdQpSolve(benchmark::State& state, SupportState support, bool warm) {
  testing::IdQpFixture& f = fixture();
  const Sequence& seq = sequence(support);
  resetIdQpWarmStart(f.ws);
  std::vector<double> us;
  us.reserve(1 << 20);
  std::vector<double> fastest(kTicks, 1e300);
  long iterations = 0, solves = 0, not_ok = 0;
  int max_iterations = 0;
  int k = 0;
  for (auto _ : state) {
    const Tick& t = seq.ticks[static_cast<size_t>(k)];
    if (!warm) resetIdQpWarmStart(f.ws);
    const auto t0 = std::chrono::steady_clock::now();
    const IdQpStatus st = solveIdQp(f.model, f.idm, f.def, f.ws, seq.support, t.q, t.v, t.refs, f.out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(f.out.tau.data());
    const double dt_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    if (us.size() < us.capacity()) us.push_back(dt_us);
    fastest[static_cast<size_t>(k)] = std::min(fastest[static_cast<size_t>(k)], dt_us);
    iterations += f.out.iterations;
    max_iterations = std::max(max_iterations, f.out.iterations);
    ++solves;
    not_ok += st != IdQpStatus::Ok;
    if (++k == kTicks) k = 0;
  }
  if (not_ok > 0) state.SkipWithError("a solve was not Ok");
  state.counters["p50_us"] = percentile(us, 0.5);
  state.counters["p99_us"] = percentile(us, 0.99);
  state.counters["max_us"] = *std::max_element(us.begin(), us.end());
  double worst_tick = 0.0;
  for (const double t : fastest) {
    if (t < 1e300) worst_tick = std::max(worst_tick, t);
  }
  state.counters["worst_tick_us"] = worst_tick;
  state.counters["qp_iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["max_qp_iterations"] = max_iterations;
}
BENCHMARK_CAPTURE(BM_IdQpSolve, double_warm, SupportState::Double, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IdQpSolve, double_cold, SupportState::Double, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IdQpSolve, single_warm, SupportState::Left, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IdQpSolve, single_cold, SupportState::Left, false)->Unit(benchmark::kMicrosecond);

void BM_IdQpModelTerms(benchmark::State& state, SupportState support) {
  testing::IdQpFixture& f = fixture();
  const Sequence& seq = sequence(support);
  Data& d = f.ws.data;
  int k = 0;
  for (auto _ : state) {
    const Tick& t = seq.ticks[static_cast<size_t>(k)];
    computeAllTerms(f.model, d, t.q, t.v);
    for (int s = 0; s < 2; ++s) {
      frameJacobian(f.model, d, f.idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned, f.ws.J_sole[s]);
      f.ws.Jdot_v_sole[s] = frameJdotV(f.model, d, f.idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned);
    }
    frameJacobian(f.model, d, f.idm.torso_frame, ReferenceFrame::LocalWorldAligned, f.ws.J_frame);
    benchmark::DoNotOptimize(frameJdotV(f.model, d, f.idm.torso_frame, ReferenceFrame::LocalWorldAligned));
    benchmark::DoNotOptimize(d.M.data());
    if (++k == kTicks) k = 0;
  }
}
BENCHMARK_CAPTURE(BM_IdQpModelTerms, double, SupportState::Double)->Unit(benchmark::kMicrosecond);

// the problems of one warm pass over the sequence, each with the previous tick's active set
struct RecordedQps {
  std::vector<QpProblem> problems;
  std::vector<std::vector<int>> warm;
};

const RecordedQps& recorded(SupportState support) {
  auto make = [](SupportState s) {
    testing::IdQpFixture& f = fixture();
    const Sequence& seq = sequence(s);
    RecordedQps r;
    resetIdQpWarmStart(f.ws);
    const int c = s == SupportState::Double ? 2 : 1;
    std::vector<int> last;
    for (const Tick& t : seq.ticks) {
      solveIdQp(f.model, f.idm, f.def, f.ws, s, t.q, t.v, t.refs, f.out);
      r.problems.push_back(f.ws.qp[c - 1]);
      r.warm.push_back(last);
      const QpResult& qr = f.ws.qp_result[static_cast<int>(s)];
      last.assign(qr.active.data(), qr.active.data() + qr.n_active);
    }
    return r;
  };
  static const RecordedQps both = make(SupportState::Double);
  static const RecordedQps left = make(SupportState::Left);
  return support == SupportState::Double ? both : left;
}

void BM_IdQpQpOnly(benchmark::State& state, SupportState support, bool warm) {
  const RecordedQps& rec = recorded(support);
  const QpDims dims = dimsOf(rec.problems.front());
  QpWorkspace ws = makeQpWorkspace(dims);
  QpResult res = makeQpResult(dims);
  const QpSettings settings = defaultIdQpDef().qp;
  int k = 0;
  long iterations = 0, solves = 0;
  for (auto _ : state) {
    const std::vector<int>& w = rec.warm[static_cast<size_t>(k)];
    solveQp(rec.problems[static_cast<size_t>(k)], settings, ws, res,
            warm ? std::span<const int>(w.data(), w.size()) : std::span<const int>());
    benchmark::DoNotOptimize(res.x.data());
    iterations += res.iterations;
    ++solves;
    if (++k == kTicks) k = 0;
  }
  state.counters["qp_iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
}
BENCHMARK_CAPTURE(BM_IdQpQpOnly, double_warm, SupportState::Double, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IdQpQpOnly, double_cold, SupportState::Double, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IdQpQpOnly, single_warm, SupportState::Left, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IdQpQpOnly, single_cold, SupportState::Left, false)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pushsim::control

BENCHMARK_MAIN();
