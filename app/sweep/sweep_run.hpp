#pragma once
// Running a sweep's cases (one shard of them) on `jobs` threads in this process, writing
// each case's file as it finishes, then results.csv and manifest.json.
#include <cstddef>
#include <filesystem>

#include "app/sweep/sweep_spec.hpp"

namespace pushsim::app {

struct SweepRunDef {
  std::filesystem::path out;   // output folder
  int jobs = 1;                // cases run at once (threads)
  std::size_t shard_index = 0;
  std::size_t shard_count = 1;
  bool resume = false;         // skip the cases whose files exist
  bool progress = true;        // a bar on a terminal, else a line per case (on stderr);
                               // why a case errored is printed either way
};

struct SweepRunReport {
  std::size_t shard_cases = 0;  // cases of the shard
  std::size_t skipped = 0;      // found finished (--resume)
  std::size_t ran = 0;
  std::size_t failures = 0;     // cases that fell, failed numerically or errored
  double wall_time = 0.0;       // of the cases run [s]
  int interrupt_signal = 0;     // a signal stopped the sweep between cases (interrupt.hpp):
                                // the finished cases are written, results.csv is not
};

/// Runs the shard's cases. @throws engine::ScenarioError for a bad spec (found before any
/// case runs, or when a case does not load); std::invalid_argument when the folder holds
/// another sweep's results, or a folder with results is given without resume.
SweepRunReport runSweep(const SweepSpec& spec, const SweepRunDef& def);

}  // namespace pushsim::app
