#include "app/sweep/sweep_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "app/runner/interrupt.hpp"
#include "app/sweep/sweep_case_run.hpp"
#include "app/sweep/sweep_cases.hpp"
#include "app/sweep/sweep_output.hpp"
#include "engine/log/atomic_file.hpp"
#include "engine/log/output_path.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

bool isFailure(const std::string& outcome) {
  return outcome == "fell" || outcome == "numerical_failure" || outcome == "event_failed" ||
         outcome == "error" || outcome == "fell_unpushed";
}

// one bar for the whole sweep on a terminal; off one, a line per case that a script can split
class SweepProgress {
 public:
  SweepProgress(bool enabled, std::size_t total, std::size_t done)
      : enabled_(enabled), tty_(::isatty(STDERR_FILENO) != 0), total_(total), done_(done), start_(done) {}

  void finished(const CaseResult& r, bool failed) {
    ++done_;
    failures_ += failed ? 1 : 0;
    // why a case errored is said even when quiet: the row only says that it did
    if (!enabled_) {
      if (!r.error.empty()) std::fprintf(stderr, "sweep: case %zu: %s\n", r.id, r.error.c_str());
      return;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double rate = static_cast<double>(done_ - start_) / std::max(elapsed, 1e-9);  // [cases/s]
    const double eta = static_cast<double>(total_ - done_) / std::max(rate, 1e-9);      // [s]
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(kWidth * done_ / std::max<std::size_t>(total_, 1));
      std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu cases, %zu failed, ETA %.0f s   ", filled,
                   "##############################", kWidth - filled, "", done_, total_, failures_, eta);
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "sweep: case=%zu outcome=%s done=%zu/%zu failed=%zu wall_time=%.3f eta=%.0f\n", r.id,
                   r.outcome.c_str(), done_, total_, failures_, r.wall_time, eta);
    }
    if (!r.error.empty()) std::fprintf(stderr, "%ssweep: case %zu: %s\n", tty_ ? "\n" : "", r.id, r.error.c_str());
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool tty_;
  std::size_t total_;
  std::size_t done_;
  std::size_t start_;
  std::size_t failures_ = 0;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

// a folder with results is continued only on request, and only with the same sweep and shard
void checkFolder(const SweepRunDef& def, const SweepManifest& now) {
  std::error_code ec;
  const bool has_manifest = std::filesystem::exists(def.out / "manifest.json", ec);
  const bool has_cases = std::filesystem::exists(def.out / "cases", ec) && !std::filesystem::is_empty(def.out / "cases", ec);
  if (!has_manifest && !has_cases) return;
  if (!def.resume) {
    throw std::invalid_argument("--out: '" + def.out.string() +
                                "' holds the results of a sweep; give --resume to continue it, or another folder");
  }
  if (!has_manifest) return;
  const SweepManifest before = readManifest(def.out);
  if (before.spec_hash != now.spec_hash || before.scenario_hash != now.scenario_hash) {
    throw std::invalid_argument("--resume: '" + def.out.string() + "' holds the results of another spec or scenario (spec hash " +
                                before.spec_hash + ", scenario hash " + before.scenario_hash + "; now " + now.spec_hash +
                                ", " + now.scenario_hash + ")");
  }
  if (before.shard_index != now.shard_index || before.shard_count != now.shard_count) {
    throw std::invalid_argument("--resume: '" + def.out.string() + "' holds shard " + std::to_string(before.shard_index) +
                                "/" + std::to_string(before.shard_count) + ", not " + std::to_string(now.shard_index) +
                                "/" + std::to_string(now.shard_count));
  }
}

}  // namespace

SweepRunReport runSweep(const SweepSpec& spec, const SweepRunDef& def) {
  if (def.jobs < 1 || def.jobs > 1024) throw std::invalid_argument("--jobs: must be in 1..1024");
  const std::vector<std::size_t> cases = shardCases(spec.case_count, def.shard_index, def.shard_count);
  SweepManifest manifest;
  manifest.pushsim_version = PUSHSIM_VERSION;
  manifest.spec = spec.path;
  manifest.spec_hash = hexHash(spec.hash);
  manifest.scenario = spec.scenario_path;
  manifest.scenario_hash = hexHash(engine::loadScenario(spec.scenario_path).hash);
  manifest.kind = caseKindName(spec.kind);
  manifest.case_count = spec.case_count;
  manifest.shard_index = def.shard_index;
  manifest.shard_count = def.shard_count;
  manifest.shard_cases = cases.size();

  // every check before the first simulation: a bad axis found after an hour loses the hour
  validateSweepAxes(spec);
  engine::prepareOutputFolder(def.out, "--out");
  checkFolder(def, manifest);
  engine::prepareOutputFolder(def.out / "cases", "--out");
  engine::writeFileAtomic(def.out / "manifest.json", manifestJson(manifest));

  const std::string header = csvHeader(resultColumns(spec));
  std::vector<std::string> rows(cases.size());
  std::vector<std::size_t> pending;  // indices into cases
  SweepRunReport report;
  report.shard_cases = cases.size();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (const std::optional<std::string> row = def.resume ? readCaseRow(def.out, cases[i], header) : std::nullopt) {
      rows[i] = *row;
      ++report.skipped;
    } else {
      pending.push_back(i);
    }
  }

  SweepProgress progress(def.progress, cases.size(), report.skipped);
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  const auto start = std::chrono::steady_clock::now();
  auto work = [&] {
    // a signal stops the sweep between cases: the cases in flight finish and are written
    for (std::size_t k = next++; k < pending.size() && !stop && interruptSignal() == 0; k = next++) {
      const std::size_t i = pending[k];
      try {
        const CaseResult r = runCase(spec, cases[i]);
        const std::string row = caseRow(spec, r);
        writeCaseFile(def.out, cases[i], header, row);
        const std::lock_guard<std::mutex> lock(mutex);
        rows[i] = row;
        ++report.ran;
        const bool failed = isFailure(r.outcome);
        report.failures += failed ? 1 : 0;
        progress.finished(r, failed);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  const int n = std::max(1, std::min<int>(def.jobs, static_cast<int>(pending.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  report.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if ((report.interrupt_signal = interruptSignal()) != 0) return report;  // no results.csv: --resume

  // cases ascend within a shard, so the rows are in case order
  std::string csv = header + "\n";
  for (const std::string& row : rows) csv += row + "\n";
  engine::writeFileAtomic(def.out / "results.csv", csv);
  manifest.finished = cases.size();
  engine::writeFileAtomic(def.out / "manifest.json", manifestJson(manifest));
  return report;
}

}  // namespace pushsim::app
