#pragma once
// A whole headless run: scenario in, log.csv and summary.json out (atomically).
#include <filesystem>
#include <functional>
#include <string>

#include "app/runner/sim_loop.hpp"

namespace pushsim::app {

struct RunOptions {
  std::filesystem::path out_dir;       // empty: write nothing
  bool progress = false;               // draw a progress bar on stderr
  // called after every tick, e.g. to render frames; may be empty
  std::function<void(const SimLoop&)> on_tick;
  // stop at the next tick when a signal asks to (interrupt.hpp); off for the runs inside a
  // search or a sweep case, whose result would otherwise be a run cut short
  bool stop_on_interrupt = false;
};

struct RunResult {
  RunStatus status = RunStatus::Running;
  double sim_time = 0.0;           // [s]
  double wall_time = 0.0;          // [s]
  double real_time_factor = 0.0;   // sim_time / wall_time
  bool fell = false;
  double fall_time = 0.0;          // [s]
  double final_com_deviation = 0.0;  // [m]
  double max_com_deviation = 0.0;    // [m]
  std::string summary_json;          // the summary document
  int interrupt_signal = 0;          // status Interrupted: the signal that stopped it
};

/// Runs the loop to completion, or until a signal asks to stop (interrupt.hpp: status
/// Interrupted, the outputs up to that tick written as for a finished run). Writes
/// out_dir/log.csv and out_dir/summary.json.
/// @throws std::runtime_error on I/O failure.
RunResult runHeadless(SimLoop& loop, const RunOptions& options);

}  // namespace pushsim::app
