// Speed of the ZMP preview controller (control/walking/zmp_preview.hpp) on one core, for the
// humanoid (z_c = 0.78 m) with a 1.6 s window at the two preview rates: T = 5 ms, N_L = 320
// and T = 1 ms, N_L = 1600.
// - design: the DARE of the 4-state augmented system and the N_L preview gains, once per
//   parameter change;
// - step: one preview period for both axes (the window sum dominates: 2 N_L products);
// - read: the CoM and ZMP at a time inside the period, what the 1 kHz tick calls.
// Run: build/bench/walking/walking_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "control/walking/zmp_preview.hpp"

namespace pushsim::control {
namespace {

ZmpPreviewDef humanoidDef(double period, int samples) {
  ZmpPreviewDef def = defaultZmpPreviewDef();
  def.com_height = 0.78;
  def.period = period;
  def.preview_samples = samples;
  return def;
}

// a sideways sway of +-0.1 m every 1.1 s while stepping 0.15 m forward
Eigen::Matrix2Xd walkingReference(double period, int columns) {
  const int half = static_cast<int>(1.1 / period);
  Eigen::Matrix2Xd r(2, columns);
  for (int k = 0; k < columns; ++k) {
    r.col(k) << 0.15 * (k / half), (k / half) % 2 == 0 ? 0.1 : -0.1;
  }
  return r;
}

void BM_ZmpPreviewDesign(benchmark::State& state, double period, int samples) {
  const ZmpPreviewDef def = humanoidDef(period, samples);
  double residual = 0.0, iterations = 0.0;
  for (auto _ : state) {
    const ZmpPreviewGains g = designZmpPreview(def);
    residual = g.dare.residual;
    iterations = g.dare.iterations;
    benchmark::DoNotOptimize(g.Gd.data());
  }
  state.counters["dare_residual"] = residual;
  state.counters["doubling_steps"] = iterations;
}
BENCHMARK_CAPTURE(BM_ZmpPreviewDesign, T5ms_N320, 0.005, 320)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ZmpPreviewDesign, T1ms_N1600, 0.001, 1600)->Unit(benchmark::kMicrosecond);

// steps through a long walking reference, restarting at its end
void BM_ZmpPreviewStep(benchmark::State& state, double period, int samples) {
  const ZmpPreviewGains g = designZmpPreview(humanoidDef(period, samples));
  if (g.status != ZmpPreviewStatus::Ok) {
    state.SkipWithError(g.message.c_str());
    return;
  }
  const int steps = 4 * samples;
  const Eigen::Matrix2Xd ref = walkingReference(period, steps + samples + 1);
  ZmpPreviewState s = initialZmpPreviewState(g, Eigen::Vector2d::Zero());
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stepZmpPreview(g, s, ref.middleCols(k, samples + 1)));
    if (++k == steps) {
      k = 0;
      s = initialZmpPreviewState(g, Eigen::Vector2d::Zero());
    }
  }
}
BENCHMARK_CAPTURE(BM_ZmpPreviewStep, T5ms_N320, 0.005, 320)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_ZmpPreviewStep, T1ms_N1600, 0.001, 1600)->Unit(benchmark::kNanosecond);

// the 1 kHz read of a 5 ms preview: five instants per period
void BM_ZmpPreviewRead(benchmark::State& state) {
  const double T = 0.005;
  const ZmpPreviewGains g = designZmpPreview(humanoidDef(T, 320));
  if (g.status != ZmpPreviewStatus::Ok) {
    state.SkipWithError(g.message.c_str());
    return;
  }
  const Eigen::Matrix2Xd ref = walkingReference(T, 600);
  ZmpPreviewState s = initialZmpPreviewState(g, Eigen::Vector2d::Zero());
  for (int k = 0; k < 200; ++k) stepZmpPreview(g, s, ref.middleCols(k, 321));
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(zmpPreviewReferenceAt(g, s, 0.001 * i));
    i = i == 4 ? 0 : i + 1;
  }
}
BENCHMARK(BM_ZmpPreviewRead)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace pushsim::control

BENCHMARK_MAIN();
