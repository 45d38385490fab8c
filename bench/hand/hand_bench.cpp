// Timing of the hand-contact optimizations against thesis Table 5.1 (Gurobi, ms) and the
// 0.11 ms single in-contact QP. Run: build/bench/hand/hand_bench
//   BM_ContactSelection/<dZ steps>/<contacts>/<model>/<prune>: the MIQP of eqs. 5.19-5.20
//     (model 0 = QP1 as in the thesis, 1 = exact QP2, 2 = McCormick QP2; prune 0 solves
//     every per-contact problem, as a full MIQP enumeration would)
//   BM_InContact*: one force QP for one step, cycling through 1024 random cases
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "control/hand/contact_selection.hpp"
#include "control/hand/force_qp1.hpp"
#include "control/hand/force_qp2.hpp"
#include "control/hand/force_qp2_exact.hpp"

namespace pushsim::control {
namespace {

// thesis Table 5.1 [ms], rows 4 / 8 / 16 dZ steps, columns 5 / 10 / 20 / 40 contacts
double thesisMs(int steps, int contacts) {
  const int col = contacts == 5 ? 0 : contacts == 10 ? 1 : contacts == 20 ? 2 : 3;
  static const double table[3][4] = {
      {1.8, 2.9, 5.4, 10.2}, {3.2, 5.2, 9.8, 19.8}, {5.2, 9.7, 18.7, 35.9}};
  const int row = steps == 4 ? 0 : steps == 8 ? 1 : 2;
  return table[row][col];
}

// a wall to the robot's left with candidate points spread over it; normals tilted up to
// 30 deg from the wall normal, mu in [0.3, 1]
std::vector<ContactCandidate> wallCandidates(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  std::vector<ContactCandidate> cands;
  for (int i = 0; i < n; ++i) {
    ContactCandidate c;
    c.p_WC << 0.6 * U(rng), 0.5, 0.9 + 0.3 * U01(rng);
    Eigen::Vector3d nrm(0.5 * U(rng), -1.0, 0.5 * U(rng));
    nrm.normalize();
    const Eigen::Vector3d b = nrm.cross(Eigen::Vector3d::UnitZ()).normalized();
    c.R_CW.row(0) = b.transpose();
    c.R_CW.row(1) = nrm.cross(b).transpose();
    c.R_CW.row(2) = nrm.transpose();
    c.mu = 0.3 + 0.7 * U01(rng);
    c.fn_max = 200.0;
    cands.push_back(c);
  }
  return cands;
}

// steps of a push away from the wall, each with a non-zero dZ
std::vector<HorizonStep> pushSteps(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<HorizonStep> steps(static_cast<std::size_t>(n));
  for (HorizonStep& st : steps) {
    st.com.p_WCom << 0.05 * U(rng), 0.05 * U(rng), 0.78;
    st.com.a_WCom_xy << 0.5 * U(rng), 1.5 + 0.5 * U(rng);
    st.dZ << 0.01 * U(rng), -0.03 + 0.01 * U(rng);
  }
  return steps;
}

void BM_ContactSelection(benchmark::State& state) {
  const int n_steps = static_cast<int>(state.range(0));
  const int n_contacts = static_cast<int>(state.range(1));
  const ContactSelectionDef sdef{static_cast<ForceModel>(state.range(2)), state.range(3) != 0};
  std::mt19937_64 rng(7);
  const std::vector<ContactCandidate> cands = wallCandidates(n_contacts, rng);
  const std::vector<HorizonStep> steps = pushSteps(n_steps, rng);
  const HandDef def;
  ContactSelection sel = makeContactSelection(n_steps);
  const auto reachable = [](int) { return true; };
  for (auto _ : state) {
    selectContact(def, sdef, steps, cands, reachable, sel);
    benchmark::DoNotOptimize(sel.best);
    benchmark::DoNotOptimize(sel.cost);
  }
  if (sel.status != HandStatus::Optimal) state.SkipWithError("selection found no contact");
  state.counters["thesis_ms"] = thesisMs(n_steps, n_contacts);
  state.counters["best"] = sel.best;
  state.counters["infeasible"] = sel.n_infeasible;
}
BENCHMARK(BM_ContactSelection)
    ->ArgNames({"steps", "contacts", "model", "prune"})
    ->ArgsProduct({{4, 8, 16}, {5, 10, 20, 40}, {0}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContactSelection)
    ->ArgNames({"steps", "contacts", "model", "prune"})
    ->ArgsProduct({{4, 16}, {5, 40}, {1, 2}, {0}})
    ->Unit(benchmark::kMicrosecond);

struct InContactCases {
  std::vector<ContactCandidate> contacts;
  std::vector<HorizonStep> steps;
};

InContactCases inContactCases() {
  std::mt19937_64 rng(11);
  InContactCases c;
  c.contacts = wallCandidates(1024, rng);
  c.steps = pushSteps(1024, rng);
  return c;
}

void BM_InContactQp1(benchmark::State& state) {
  const InContactCases c = inContactCases();
  const HandDef def;
  std::size_t i = 0;
  int optimal = 0;
  for (auto _ : state) {
    const HandForce f = solveQp1(def, c.steps[i].com, c.steps[i].dZ, c.contacts[i]);
    benchmark::DoNotOptimize(f.f_W);
    optimal += f.status == HandStatus::Optimal;
    i = (i + 1) & 1023;
  }
  state.counters["thesis_us"] = 110.0;
  state.counters["optimal_fraction"] =
      static_cast<double>(optimal) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_InContactQp1);

void BM_InContactQp2Exact(benchmark::State& state) {
  const InContactCases c = inContactCases();
  const HandDef def;
  Qp2ExactWorkspace ws = makeQp2ExactWorkspace();
  std::size_t i = 0;
  int optimal = 0;
  for (auto _ : state) {
    const HandForce f =
        solveQp2Exact(def, c.steps[i].com, c.steps[i].dZ, c.steps[i].slack, c.contacts[i], ws);
    benchmark::DoNotOptimize(f.f_W);
    optimal += f.status == HandStatus::Optimal;
    i = (i + 1) & 1023;
  }
  state.counters["thesis_us"] = 110.0;
  state.counters["optimal_fraction"] =
      static_cast<double>(optimal) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_InContactQp2Exact);

void BM_InContactQp2McCormick(benchmark::State& state) {
  const InContactCases c = inContactCases();
  const HandDef def;
  Qp2Workspace ws = makeQp2Workspace();
  std::size_t i = 0;
  int optimal = 0;
  for (auto _ : state) {
    const Qp2Result r =
        solveQp2McCormick(def, c.steps[i].com, c.steps[i].dZ, c.steps[i].slack, c.contacts[i], ws);
    benchmark::DoNotOptimize(r.force.f_W);
    optimal += r.force.status == HandStatus::Optimal;
    i = (i + 1) & 1023;
  }
  state.counters["thesis_us"] = 110.0;
  state.counters["optimal_fraction"] =
      static_cast<double>(optimal) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_InContactQp2McCormick);

// once in contact over a whole horizon: one candidate, 16 steps (the "single QP" of
// sec. 5.4.1 if it spans the horizon)
void BM_InContactHorizon(benchmark::State& state) {
  std::mt19937_64 rng(7);
  std::vector<ContactCandidate> cands(1);  // the wall point straight to the left
  cands[0].p_WC << 0.0, 0.5, 1.0;
  cands[0].R_CW << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  const std::vector<HorizonStep> steps = pushSteps(16, rng);
  const HandDef def;
  ContactSelection sel = makeContactSelection(16);
  const ContactSelectionDef sdef{static_cast<ForceModel>(state.range(0)), false};
  for (auto _ : state) {
    selectContact(
        def, sdef, steps, cands, [](int) { return true; }, sel);
    benchmark::DoNotOptimize(sel.cost);
  }
  if (sel.status != HandStatus::Optimal) state.SkipWithError("contact infeasible");
  state.counters["thesis_us"] = 110.0;
}
BENCHMARK(BM_InContactHorizon)
    ->ArgName("model")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pushsim::control

BENCHMARK_MAIN();
