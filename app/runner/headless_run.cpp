#include "app/runner/headless_run.hpp"

#include <unistd.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cstdio>
#include <optional>

#include "app/runner/interrupt.hpp"
#include "app/runner/run_summary.hpp"
#include "app/runner/tick_log.hpp"
#include "control/walking/walking_plan_view.hpp"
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

// the plan's footsteps, the two start soles first (step -1): the sole rectangle's centre
// and heading, its size, and the planned touchdown
void writeFootstepsCsv(const std::filesystem::path& path, const control::WalkingPlanView& plan) {
  engine::CsvWriter csv(path, {"step", "side", "x", "y", "yaw", "length", "width", "t_touchdown"});
  const control::SoleRectangle& r = plan.sole;
  const Eigen::Vector2d c_S = r.center();
  Eigen::VectorXd row(8);
  for (std::size_t k = 0; k < plan.footsteps.size(); ++k) {
    const control::PlannedFootstep& f = plan.footsteps[k];
    const Eigen::Vector2d c_W = f.pose.p_W + Eigen::Rotation2Dd(f.pose.yaw) * c_S;
    row << (k < 2 ? -1.0 : static_cast<double>(k - 2)), (f.side == control::Side::Left ? 0.0 : 1.0), c_W.x(),
        c_W.y(), f.pose.yaw, r.x_max - r.x_min, r.y_max - r.y_min, f.t_touchdown;
    csv.writeRow(row);
  }
  csv.commit();
}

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
  int interrupted = 0;
  while (!loop.finished()) {
    if (options.stop_on_interrupt && (interrupted = interruptSignal()) != 0) break;
    loop.tick();
    // no row for a tick that did not run, nor after a state that is not finite
    if (loop.status() == RunStatus::NumericalFailure || loop.status() == RunStatus::EventFailed) break;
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
  result.status = interrupted != 0 ? RunStatus::Interrupted : loop.status();
  result.interrupt_signal = interrupted;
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
    if (const control::WalkingPlanView* plan = loop.controller().walkingPlan()) {
      writeFootstepsCsv(options.out_dir / "footsteps.csv", *plan);
    }
    engine::writeFileAtomic(options.out_dir / "summary.json", result.summary_json);
  }
  return result;
}

}  // namespace pushsim::app
