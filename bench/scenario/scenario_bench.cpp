// Loading a scenario with many timed events: the values in force before an event are carried
// along, not recomputed from every earlier one (issue 18: 10,000 events took 12 s, quadratic).
// Fitted to N: a small RMS says linear (a quadratic load leaves a large one). Run:
// build/bench/scenario/scenario_bench
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::engine {
namespace {

// the humanoid standing, and `n` events alternating a knee gain and a gain with an actuation
// change (the scenario loader test's ManyEventsCarryTheValuesInForce)
std::string eventsYaml(int n) {
  std::string yaml = std::string("robot:\n  urdf: ") + PUSHSIM_SOURCE_DIR "/assets/humanoid/humanoid.urdf\n" +
                     "duration: " + std::to_string(n * 1e-3 + 1.0) + "\nevents:\n";
  for (int i = 0; i < n; ++i) {
    const std::string t = std::to_string(i * 1e-3);
    yaml += i % 2 == 0 ? "  - {t: " + t + ", controller: {kp: {l_knee: " + std::to_string(100 + i % 50) + "}}}\n"
                       : "  - {t: " + t + ", controller: {kp: {r_knee: " + std::to_string(200 + i % 50) +
                             "}}, actuation: {cutoff: " + std::to_string(10 + i % 5) + "}}\n";
  }
  return yaml;
}

void BM_LoadScenarioEvents(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const YAML::Node tree = YAML::Load(eventsYaml(n));
  for (auto _ : state) {
    const Scenario s = loadScenarioTree(tree, "events.yaml");
    benchmark::DoNotOptimize(s.events.size());
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_LoadScenarioEvents)->Arg(1000)->Arg(4000)->Arg(10000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

}  // namespace
}  // namespace pushsim::engine
BENCHMARK_MAIN();
