// What a sweep costs per case beyond the simulation (issue 16: <= 5 ms): loading the case's
// scenario from the spec's tree, and writing its row atomically. Run: build/bench/sweep/sweep_bench
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/sweep/sweep_case_run.hpp"
#include "app/sweep/sweep_cases.hpp"
#include "app/sweep/sweep_output.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pushsim::app;

// a spec over the LQR standing scenario: 16 directions x 4 impulses
SweepSpec benchSpec(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << "scenario: " PUSHSIM_SOURCE_DIR "/scenarios/lqr_push_double_support.yaml\n"
                         "axes:\n"
                         "  - {key: push.direction, range: {from: 0, to: 337.5, step: 22.5}}\n"
                         "  - {key: push.magnitude, values: [2, 4, 6, 8]}\n";
  return loadSweepSpec(spec.string());
}

const fs::path kDir = fs::temp_directory_path() / ("pushsim_sweep_bench_" + std::to_string(::getpid()));

void BM_LoadCaseScenario(benchmark::State& state) {
  const SweepSpec spec = benchSpec(kDir);
  std::size_t id = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(loadCaseScenario(spec, id));
    id = (id + 1) % spec.case_count;
  }
}
BENCHMARK(BM_LoadCaseScenario)->Unit(benchmark::kMillisecond);

void BM_WriteCaseRow(benchmark::State& state) {
  const SweepSpec spec = benchSpec(kDir);
  const std::string header = csvHeader(resultColumns(spec));
  CaseResult r;
  r.outcome = "completed";
  r.figures = {"false", "", "0.0123", "0.0045"};
  r.wall_time = 1.25;
  std::size_t id = 0;
  for (auto _ : state) {
    r.id = id;
    writeCaseFile(kDir / "out", id, header, caseRow(spec, r));
    id = (id + 1) % spec.case_count;
  }
  fs::remove_all(kDir);
}
BENCHMARK(BM_WriteCaseRow)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
