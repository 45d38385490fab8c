#include "app/cli/sweep_command.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/runner/interrupt.hpp"
#include "app/sweep/sweep_run.hpp"
#include "app/sweep/sweep_spec.hpp"

namespace pushsim::app {
namespace {

struct SweepArgs {
  std::string spec;
  std::string out;
  int jobs = 1;
  std::string shard = "0/1";
  bool resume = false;
  bool quiet = false;
};

// "I/N" with 0 <= I < N
void parseShard(const std::string& text, std::size_t& index, std::size_t& count) {
  const std::size_t slash = text.find('/');
  auto whole = [&](const std::string& s) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
      throw std::invalid_argument("--shard: expected I/N (e.g. 0/4), got '" + text + "'");
    }
    return static_cast<std::size_t>(std::stoul(s));
  };
  if (slash == std::string::npos) whole("");
  index = whole(text.substr(0, slash));
  count = whole(text.substr(slash + 1));
  if (count == 0 || index >= count) throw std::invalid_argument("--shard: expected 0 <= I < N, got '" + text + "'");
}

void runSweepCommand(const SweepArgs& args) {
  SweepRunDef def;
  parseShard(args.shard, def.shard_index, def.shard_count);
  def.out = args.out;
  def.jobs = args.jobs;
  def.resume = args.resume;
  def.progress = !args.quiet;
  const SweepSpec spec = loadSweepSpec(args.spec);
  installInterruptHandlers();
  const SweepRunReport r = runSweep(spec, def);
  if (r.interrupt_signal != 0) {
    std::fprintf(stderr, "pushsim sweep: interrupted by signal %d after %zu cases; the finished cases are in %s/cases, "
                 "--resume goes on\n", r.interrupt_signal, r.ran, args.out.c_str());
    throw CLI::RuntimeError(interruptExitCode(r.interrupt_signal));
  }
  if (!args.quiet) {
    std::printf("sweep: %zu cases in shard %zu/%zu of %zu: %zu ran, %zu already done, %zu failed; %.3g cases/s\n",
                r.shard_cases, def.shard_index, def.shard_count, spec.case_count, r.ran, r.skipped, r.failures,
                r.wall_time > 0.0 ? static_cast<double>(r.ran) / r.wall_time : 0.0);
    std::printf("outputs: %s/results.csv, %s/manifest.json\n", args.out.c_str(), args.out.c_str());
  }
}

}  // namespace

void registerSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a sweep spec's cases: results.csv and manifest.json");
  cmd->add_option("spec", args->spec, "sweep spec YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "output folder")->required();
  cmd->add_option("--jobs,-j", args->jobs, "cases run at once (threads)")->capture_default_str();
  cmd->add_option("--shard", args->shard, "run only shard I of N: the cases I, I + N, I + 2N, ...")
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "continue in a folder of an interrupted run: skip the finished cases");
  cmd->add_flag("--quiet,-q", args->quiet, "no progress and no report");
  cmd->callback([args] { runSweepCommand(*args); });
}

}  // namespace pushsim::app
