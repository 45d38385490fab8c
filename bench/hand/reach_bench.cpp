// Hand reachability per planning period (issue 15, "Table 5.1 in the loop"): both arms against
// every candidate of a wall grid beside the standing humanoid. Run: build/bench/hand/reach_bench
//   BM_ContactReach/<candidates>: 20 = the scenarios' 5 x 4 grid, 40 = 10 x 4
#include <benchmark/benchmark.h>

#include <vector>

#include "app/runner/contact_reach.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

engine::Scenario reachScenario(int along) {
  engine::Scenario s = engine::loadScenario(PUSHSIM_SOURCE_DIR "/scenarios/walk_push_step.yaml");
  s.world.contact_points.clear();
  for (int i = 0; i < along; ++i) {
    for (int k = 0; k < 4; ++k) {
      engine::ContactPointDef c;
      c.p_W = Eigen::Vector3d(-0.4 + 0.8 * i / (along - 1), 0.6, 0.7 + 0.2 * k);
      c.normal_W = -Eigen::Vector3d::UnitY();
      s.world.contact_points.push_back(c);
    }
  }
  return s;
}

void BM_ContactReach(benchmark::State& state) {
  const engine::Scenario s = reachScenario(static_cast<int>(state.range(0)) / 4);
  std::unique_ptr<ContactReach> reach = ContactReach::make(s);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(s.model->nv);
  double t = 0.0;
  for (auto _ : state) {
    reach->update(s.q0, v, t);
    t += ContactReach::kPeriod;
    benchmark::DoNotOptimize(reach->state().reachable);
  }
  state.counters["reachable"] = reach->state().reachable;
}
BENCHMARK(BM_ContactReach)->Arg(20)->Arg(40)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pushsim::app
BENCHMARK_MAIN();
