#include "app/cli/bench_hand_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>
#include <thread>

#include "control/hand/hand_benchmark.hpp"
#include "engine/log/atomic_file.hpp"
#include "engine/log/output_path.hpp"

namespace pushsim::app {
namespace {

struct BenchHandArgs {
  std::int64_t cases = 2'000'000;
  std::uint64_t seed = 1;
  int threads = static_cast<int>(std::thread::hardware_concurrency());
  std::string csv;
  double kappa = control::HandDef{}.kappa;
  double fn_max = control::HandBenchmarkDef{}.fn_max;
  double dz_max_x = control::HandBenchmarkDef{}.dz_max.x();
  double dz_max_y = control::HandBenchmarkDef{}.dz_max.y();
  double slack_max = control::HandBenchmarkDef{}.slack_max;
  double max_tilt_deg = control::HandBenchmarkDef{}.normal_max_tilt * 180.0 / 3.141592653589793;
};

// one row of the report: name, measured value, thesis value (NaN if none), unit
struct Row {
  const char* metric;
  double measured;
  double thesis;
  const char* unit;
};

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// CLI11's PositiveNumber prints DBL_MAX in its message; these say what is wanted
const CLI::Validator kPositiveInteger(
    [](std::string& text) -> std::string {
      std::size_t used = 0;
      try {
        const long long v = std::stoll(text, &used);
        if (used == text.size() && v > 0) return "";
      } catch (const std::exception&) {
      }
      return "must be a whole number > 0, got '" + text + "'";
    },
    "INT>0");
const CLI::Validator kNonNegativeInteger(
    [](std::string& text) -> std::string {
      std::size_t used = 0;
      try {
        if (!text.empty() && text[0] != '-') {
          std::stoull(text, &used);
          if (used == text.size()) return "";
        }
      } catch (const std::exception&) {
      }
      return "must be a whole number >= 0, got '" + text + "'";
    },
    "UINT");
const CLI::Validator kPositiveReal(
    [](std::string& text) -> std::string {
      std::size_t used = 0;
      try {
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v) && v > 0.0) return "";
      } catch (const std::exception&) {
      }
      return "must be a number > 0, got '" + text + "'";
    },
    "REAL>0");

std::string formatValue(double v, const char* unit) {
  char buf[64];
  if (std::string(unit) == "%") {
    std::snprintf(buf, sizeof buf, "%.2f %%", v);
  } else if (v != 0.0 && (std::abs(v) < 1e-3 || std::abs(v) >= 1e5)) {
    std::snprintf(buf, sizeof buf, "%.3g %s", v, unit);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f %s", v, unit);
  }
  return buf;
}

int runBenchHand(const BenchHandArgs& args) {
  control::HandBenchmarkDef def = control::defaultHandBenchmarkDef();
  def.cases = args.cases;
  def.seed = args.seed;
  def.hand.kappa = args.kappa;
  def.fn_max = args.fn_max;
  def.dz_max << args.dz_max_x, args.dz_max_y;
  def.slack_max = args.slack_max;
  def.normal_max_tilt = args.max_tilt_deg * 3.141592653589793 / 180.0;
  control::validateHandBenchmarkDef(def);  // std::invalid_argument -> exit 2
  // fail before a long run, not after it
  if (!args.csv.empty()) engine::prepareOutputFile(args.csv, "--csv");

  const auto t0 = std::chrono::steady_clock::now();
  const control::HandBenchmarkResult r = control::runHandBenchmark(def, args.threads);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const double pct = 100.0;
  const Row rows[] = {
      {"QP1 success rate", pct * r.qp1.success_rate, 36.1, "%"},
      {"QP1 mean force", r.qp1.mean_force, 28.0, "N"},
      {"QP2 success rate (McCormick)", pct * r.qp2.success_rate, 73.6, "%"},
      {"QP2 mean force (McCormick)", r.qp2.mean_force, 11.7, "N"},
      {"QP2 max violation |W - S fz| / pz", r.qp2_max_line_gap, 0.037, "N"},
      {"QP2 mean violation |W - S fz| / pz", r.qp2_mean_line_gap, kNone, "N"},
      {"QP2 max pyramid violation of unrelaxed force", r.qp2_max_pyramid_violation, kNone, "N"},
      {"QP2 max slack-box violation of realised S", r.qp2_max_consistent_slack_violation, kNone,
       "m"},
      {"QP2 exact success rate", pct * r.qp2_exact.success_rate, kNone, "%"},
      {"QP2 exact mean force", r.qp2_exact.mean_force, kNone, "N"},
      {"QP2 exact max ZMP error", r.qp2_exact_max_zmp_error, kNone, "m"},
  };

  std::printf("pushsim bench-hand: thesis sec. 5.4.1, %lld cases, seed %llu, %d threads, %.1f s\n",
              static_cast<long long>(r.cases), static_cast<unsigned long long>(def.seed),
              args.threads, seconds);
  std::printf(
      "  kappa %.3g, fn_max %.4g N, mu in [%.2f, %.2f], |dZ_x| <= %.3f m, |dZ_y| <= %.3f m, "
      "|S_z| <= %.3f m, normal tilt <= %.1f deg\n",
      def.hand.kappa, def.fn_max, def.mu_min, def.mu_max, def.dz_max.x(), def.dz_max.y(),
      def.slack_max, args.max_tilt_deg);
  std::printf("  %-44s %16s %10s\n", "", "measured", "thesis");
  for (const Row& row : rows) {
    const std::string thesis = std::isnan(row.thesis) ? "-" : formatValue(row.thesis, row.unit);
    std::printf("  %-44s %16s %10s\n", row.metric, formatValue(row.measured, row.unit).c_str(),
                thesis.c_str());
  }
  std::printf("  cross-checks (must be 0): solver failures %lld, ordering violations %lld\n",
              static_cast<long long>(r.solver_failures),
              static_cast<long long>(r.ordering_violations));

  if (!args.csv.empty()) {
    std::ostringstream csv;
    csv.precision(17);
    csv << "metric,measured,thesis,unit\n";
    for (const Row& row : rows) {
      csv << row.metric << ',' << row.measured << ',';
      if (!std::isnan(row.thesis)) {
        csv.precision(6);  // the thesis figures are short decimals
        csv << row.thesis;
        csv.precision(17);
      }
      csv << ',' << row.unit << '\n';
    }
    csv << "cases," << r.cases << ",2000000,\n";
    csv << "solver failures," << r.solver_failures << ",,\n";
    csv << "ordering violations," << r.ordering_violations << ",,\n";
    engine::writeFileAtomic(args.csv, csv.str());
    std::printf("  wrote %s\n", args.csv.c_str());
  }
  return (r.solver_failures == 0 && r.ordering_violations == 0) ? 0 : 1;
}

}  // namespace

void registerBenchHandCommand(CLI::App& app) {
  auto args = std::make_shared<BenchHandArgs>();
  if (args->threads < 1) args->threads = 1;
  CLI::App* cmd = app.add_subcommand(
      "bench-hand", "Thesis sec. 5.4.1: success rate and force of QP1 vs QP2 (McCormick)");
  cmd->add_option("--cases", args->cases, "number of random cases")
      ->check(kPositiveInteger)
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "random seed")
      ->check(kNonNegativeInteger)
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")
      ->check(kPositiveInteger)
      ->capture_default_str();
  cmd->add_option("--csv", args->csv, "also write the table to this CSV file");
  cmd->add_option("--kappa", args->kappa, "weight of f_n^2 in the force cost")
      ->check(kPositiveReal)
      ->capture_default_str();
  cmd->add_option("--fn-max", args->fn_max, "normal force limit [N]")
      ->check(kPositiveReal)
      ->capture_default_str();
  cmd->add_option("--dz-max-x", args->dz_max_x, "dZ_x uniform in [-v, v] [m]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--dz-max-y", args->dz_max_y, "dZ_y uniform in [-v, v] [m]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--slack-max", args->slack_max, "QP2 slack box [-v, v]^2 [m]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--max-tilt-deg", args->max_tilt_deg,
                  "contact normals uniform within this angle of the wall normal [deg]")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  cmd->callback([args] {
    const int code = runBenchHand(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace pushsim::app
