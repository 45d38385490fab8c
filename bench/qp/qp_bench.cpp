// Goldfarb-Idnani solve times on random dense problems (n variables, 2n inequalities,
// n/4 equalities, bounds on half the variables), cold and warm-started from the previous
// active set after a small change of g (a control tick). Run: build/bench/qp/qp_bench
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "control/qp/qp_solver.hpp"

namespace pushsim::control {
namespace {

QpProblem randomProblem(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> N01(0.0, 1.0);
  const QpDims dims{n, n / 4, 2 * n};
  QpProblem p = makeQpProblem(dims);
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = N01(rng);
  p.H = M * M.transpose() + static_cast<double>(n) * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) {
    x0(i) = N01(rng);
    p.g(i) = 5.0 * N01(rng) * n;
  }
  for (int i = 0; i < dims.n_eq; ++i) {
    for (int j = 0; j < n; ++j) p.A_eq(i, j) = N01(rng);
    p.b_eq(i) = p.A_eq.row(i).dot(x0);
  }
  for (int i = 0; i < dims.n_in; ++i) {
    for (int j = 0; j < n; ++j) p.C_in(i, j) = N01(rng);
    p.d_in(i) = p.C_in.row(i).dot(x0) - std::abs(N01(rng));
  }
  for (int i = 0; i < n; i += 2) {
    p.lb(i) = x0(i) - 1.0;
    p.ub(i) = x0(i) + 1.0;
  }
  return p;
}

void BM_GoldfarbIdnani(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool warm = state.range(1) != 0;
  std::mt19937_64 rng(3);
  QpProblem p = randomProblem(n, rng);
  QpWorkspace ws = makeQpWorkspace(dimsOf(p));
  QpResult prev = makeQpResult(dimsOf(p));
  QpResult r = makeQpResult(dimsOf(p));
  solveQp(p, defaultQpSettings(), ws, prev);
  const Eigen::VectorXd g0 = p.g;
  std::normal_distribution<double> N01(0.0, 1.0);
  Eigen::VectorXd dg(n);
  for (int i = 0; i < n; ++i) dg(i) = 0.01 * N01(rng) * n;
  double iterations = 0.0;
  int k = 0;
  for (auto _ : state) {
    p.g = g0 + ((k++ & 1) ? dg : -dg);  // alternate between two nearby problems
    if (warm) {
      solveQp(p, defaultQpSettings(), ws, r,
              std::span<const int>(prev.active.data(), prev.n_active));
    } else {
      solveQp(p, defaultQpSettings(), ws, r);
    }
    iterations += r.iterations;
    benchmark::DoNotOptimize(r.x.data());
  }
  if (r.status != QpStatus::Optimal) state.SkipWithError("not optimal");
  state.counters["active"] = r.n_active;
  state.counters["iterations"] = iterations / static_cast<double>(state.iterations());
}
BENCHMARK(BM_GoldfarbIdnani)
    ->ArgNames({"n", "warm"})
    ->ArgsProduct({{5, 10, 25, 50, 100, 200}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pushsim::control

BENCHMARK_MAIN();
