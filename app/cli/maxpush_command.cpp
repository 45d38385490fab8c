#include "app/cli/maxpush_command.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "app/runner/interrupt.hpp"
#include "app/runner/max_push_search.hpp"
#include "engine/log/atomic_file.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/log/output_path.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

// the eight push directions in the ground plane, by name (the diagonals are unit vectors)
struct NamedDirection {
  const char* name;
  double x, y;
};
constexpr double kDiag = 0.70710678118654752;
constexpr NamedDirection kDirections[] = {
    {"+x", 1.0, 0.0},     {"-x", -1.0, 0.0},     {"+y", 0.0, 1.0},      {"-y", 0.0, -1.0},
    {"+x+y", kDiag, kDiag}, {"+x-y", kDiag, -kDiag}, {"-x+y", -kDiag, kDiag}, {"-x-y", -kDiag, -kDiag},
};

const char* directionName(const Eigen::Vector3d& d) {
  for (const NamedDirection& n : kDirections) {
    if (d.isApprox(Eigen::Vector3d(n.x, n.y, 0.0))) return n.name;
  }
  return "custom";
}

// what the thesis reports for this push direction
const char* thesisNote(const Eigen::Vector3d& d) {
  if (std::abs(d.x()) > 0.9) return "sim: 15 Ns recovered by LQR, PD-diag fell (Fig. 3.4)";
  if (std::abs(d.y()) > 0.9) return "robot: 8.1-8.6 Ns lateral (lower body)";
  return "-";
}

struct MaxPushArgs {
  std::string scenario;
  std::vector<std::string> dirs = {"x"};
  MaxPushDef def;
  std::vector<double> point = {0.0, 0.0, 0.2};
  std::string out;
  std::string trials_out;
  bool quiet = false;
};

Eigen::Vector3d parseDirection(const std::string& s) {
  const std::string name = !s.empty() && s[0] != '+' && s[0] != '-' ? "+" + s : s;
  for (const NamedDirection& n : kDirections) {
    if (name == n.name) return Eigen::Vector3d(n.x, n.y, 0.0);
  }
  throw std::invalid_argument("--dir: expected x, -x, y, -y, x+y, x-y, -x+y, -x-y, all or all8, got '" + s + "'");
}

void runMaxPushCommand(const MaxPushArgs& args) {
  const engine::Scenario scenario = engine::loadScenario(args.scenario);
  std::vector<Eigen::Vector3d> dirs;
  for (const std::string& d : args.dirs) {
    if (d == "all" || d == "all8") {
      for (const NamedDirection& n : kDirections) {
        if (d == "all8" || n.x == 0.0 || n.y == 0.0) dirs.push_back(Eigen::Vector3d(n.x, n.y, 0.0));
      }
    } else {
      dirs.push_back(parseDirection(d));
    }
  }
  if (args.point.size() != 3) throw std::invalid_argument("--point: expected three numbers x,y,z");
  // checked before the trials, which take minutes
  if (!args.out.empty()) engine::prepareOutputFile(args.out, "--out");
  if (!args.trials_out.empty()) engine::prepareOutputFile(args.trials_out, "--trials");
  MaxPushDef def = args.def;
  if (def.link.empty()) def.link = scenario.world.trunk_frame;
  def.point_L = Eigen::Vector3d(args.point[0], args.point[1], args.point[2]);
  installInterruptHandlers();
  def.stop_on_interrupt = true;
  const std::string controller = def.controller.empty() ? scenario.controller.type : def.controller;
  if (!args.quiet) {
    std::printf("maxpush: %s, controller %s, %.3g s constant push on %s (%.3g, %.3g, %.3g) m at t = %.3g s;\n",
                scenario.name.c_str(), controller.c_str(), def.duration, def.link.c_str(),
                def.point_L.x(), def.point_L.y(), def.point_L.z(), def.start);
    if (scenario.gait_timeline) {
      std::printf("recovered = no fall and every planned step landed, %.3g s after the push and the walk\n\n",
                  def.settle);
    } else {
      std::printf("recovered = no fall and CoM within %.3g m of its start %.3g s after the push\n\n",
                  def.com_tolerance, def.settle);
    }
    std::printf("%-5s %14s %12s %15s %12s %7s  %s\n", "dir", "recovered [Ns]", "failed [Ns]",
                "peak force [N]", "LIPM CP [Ns]", "ratio", "thesis");
    std::fflush(stdout);
  }
  std::string csv =
      "scenario,controller,direction,duration,impulse_recovered,impulse_failed,bracketed,"
      "peak_force_recovered,capture_point_bound,support_distance,ratio,trials\n";
  std::string trials_csv = "scenario,controller,direction,impulse,recovered,fell,fall_time,"
                           "final_com_deviation,max_com_deviation\n";
  for (const Eigen::Vector3d& dir : dirs) {
    def.direction_W = dir;
    const MaxPushResult r = findMaxPush(scenario, def);
    if (r.interrupt_signal != 0) {
      // the directions searched to the end are written; this one's bracket is not final
      if (!args.out.empty()) engine::writeFileAtomic(args.out, csv);
      if (!args.trials_out.empty()) engine::writeFileAtomic(args.trials_out, trials_csv);
      std::fprintf(stderr, "pushsim maxpush: interrupted by signal %d in direction %s; %s holds the directions done\n",
                   r.interrupt_signal, directionName(dir), args.out.empty() ? "no --out file" : args.out.c_str());
      throw CLI::RuntimeError(interruptExitCode(r.interrupt_signal));
    }
    const double ratio = r.capture_point_bound > 0.0 ? r.recovered / r.capture_point_bound : 0.0;
    const char* name = directionName(dir);
    if (!args.quiet) {
      std::printf("%-5s %14.2f %11.2f%s %15.0f %12.1f %7.2f  %s\n", name, r.recovered, r.failed,
                  r.bracketed ? " " : "+", r.recovered / def.duration, r.capture_point_bound,
                  ratio, thesisNote(dir));
      std::fflush(stdout);
    }
    // the scenario's name is its file's: any character a file name may hold, a comma too
    const std::string prefix = engine::csvField(scenario.name) + "," + engine::csvField(controller) + "," + name + ",";
    csv += prefix;
    for (double x : {def.duration, r.recovered, r.failed}) {
      engine::appendNumber(csv, x);
      csv += ",";
    }
    csv += r.bracketed ? "1," : "0,";
    for (double x : {r.recovered / def.duration, r.capture_point_bound, r.support_distance, ratio,
                     static_cast<double>(r.trials.size())}) {
      engine::appendNumber(csv, x);
      csv += ",";
    }
    csv.back() = '\n';
    for (const PushTrial& t : r.trials) {
      trials_csv += prefix;
      for (double x : {t.impulse, t.recovered ? 1.0 : 0.0, t.fell ? 1.0 : 0.0, t.fall_time,
                       t.final_com_deviation, t.max_com_deviation}) {
        engine::appendNumber(trials_csv, x);
        trials_csv += ",";
      }
      trials_csv.back() = '\n';
    }
  }
  if (!args.quiet && !args.out.empty()) std::printf("\nwrote %s\n", args.out.c_str());
  if (!args.out.empty()) engine::writeFileAtomic(args.out, csv);
  if (!args.trials_out.empty()) engine::writeFileAtomic(args.trials_out, trials_csv);
}

}  // namespace

void registerMaxPushCommand(CLI::App& app) {
  auto args = std::make_shared<MaxPushArgs>();
  CLI::App* cmd = app.add_subcommand(
      "maxpush", "Largest recoverable torso impulse by parallel bisection of full simulations");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--dir", args->dirs, "push direction(s): x, -x, y, -y, the diagonals x+y, x-y, -x+y, -x-y, all (the four axes) or all8")->capture_default_str();
  cmd->add_option("--duration", args->def.duration, "push duration [s]")->capture_default_str();
  cmd->add_option("--controller", args->def.controller,
                  "controller type instead of the scenario's (its parameters carry over by key)");
  cmd->add_option("--out,-o", args->out, "CSV of the results, one row per direction");
  cmd->add_option("--trials", args->trials_out, "CSV of every trial");
  cmd->add_option("--start", args->def.start, "push start [s]")->capture_default_str();
  cmd->add_option("--settle", args->def.settle, "time after the push before the CoM check [s]")
      ->capture_default_str();
  cmd->add_option("--com-tolerance", args->def.com_tolerance, "recovered CoM distance [m]")
      ->capture_default_str();
  cmd->add_option("--link", args->def.link, "pushed link (default: the robot's trunk, robot.yaml `trunk`: chest for our humanoid)");
  cmd->add_option("--point", args->point, "application point in the link frame [m]")
      ->expected(3)->delimiter(',');
  cmd->add_option("--max-impulse", args->def.max_impulse, "upper end of the search [N s]")
      ->capture_default_str();
  cmd->add_option("--tolerance", args->def.tolerance, "bracket width to stop at [N s]")
      ->capture_default_str();
  cmd->add_option("--scan", args->def.scan,
                  "impulses tried in the first round, evenly up to --max-impulse (0: one per thread); "
                  "finer finds a failure below a success where the outcome is not monotonic")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", args->def.threads, "parallel trials (0: all cores)")
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", args->quiet, "no table");
  cmd->callback([args] { runMaxPushCommand(*args); });
}

}  // namespace pushsim::app
