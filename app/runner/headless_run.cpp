#include "app/runner/headless_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "app/runner/run_summary.hpp"
#include "app/runner/tick_log.hpp"
#include "engine/log/atomic_file.hpp"
#include "engine/log/csv_writer.hpp"

namespace pushsim::app {
namespace {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)) {}

  void update(double sim_t, double duration, double wall_s, bool force = false) {
    if (!enabled_ || (!force && wall_s - last_draw_ < 0.1)) return;
    last_draw_ = wall_s;
    constexpr int kWidth = 30;
    const double frac = std::min(1.0, sim_t / duration);
    const int filled = static_cast<int>(frac * kWidth);
    std::fprintf(stderr, "\r[%.*s%*s] %6.2f / %.2f s  %5.1fx real time", filled,
                 "##############################", kWidth - filled, "", sim_t, duration,
                 wall_s > 0 ? sim_t / wall_s : 0.0);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  double last_draw_ = -1.0;
};

}  // namespace

RunResult runHeadless(SimLoop& loop, const RunOptions& options) {
  const engine::Scenario& scenario = loop.scenario();
  std::optional<engine::CsvWriter> log;
  Eigen::VectorXd row;
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    if (scenario.output.log) {
      const std::vector<std::string> columns = logColumns(loop);
      log.emplace(options.out_dir / "log.csv", columns);
      row.resize(static_cast<Eigen::Index>(columns.size()));
    }
  }

  ProgressBar bar(options.progress);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (!loop.finished()) {
    loop.tick();
    if (loop.status() == RunStatus::NumericalFailure) break;
    if (log && loop.ticks() % scenario.output.log_every == 0) {
      fillLogRow(loop, row);
      log->writeRow(row);
    }
    if (options.on_tick) options.on_tick(loop);
    bar.update(loop.record().t, scenario.duration, elapsed());
  }
  bar.update(loop.record().t, scenario.duration, elapsed(), true);
  bar.finish();

  RunResult result;
  result.status = loop.status();
  result.sim_time = loop.world().time();
  result.wall_time = elapsed();
  result.real_time_factor = result.wall_time > 0 ? result.sim_time / result.wall_time : 0.0;
  result.fell = loop.fall().fell;
  result.fall_time = loop.fall().time;
  result.final_com_deviation = loop.comDeviation();
  result.max_com_deviation = loop.maxComDeviation();
  result.summary_json = summaryJson(loop, result);
  if (!options.out_dir.empty()) {
    if (log) log->commit();
    engine::writeFileAtomic(options.out_dir / "summary.json", result.summary_json);
  }
  return result;
}

}  // namespace pushsim::app
