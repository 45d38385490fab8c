#include "app/cli/sweep_merge_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/sweep/sweep_merge.hpp"

namespace pushsim::app {
namespace {

struct SweepMergeArgs {
  std::vector<std::string> shards;
  std::string out;
  bool partial = false;
  bool quiet = false;
};

}  // namespace

void registerSweepMergeCommand(CLI::App& app) {
  auto args = std::make_shared<SweepMergeArgs>();
  CLI::App* cmd = app.add_subcommand("sweep-merge", "Merge the output folders of a sweep's shards into one results.csv");
  cmd->add_option("shards", args->shards, "output folders of `pushsim sweep`")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out,-o", args->out, "output folder")->required();
  cmd->add_flag("--partial", args->partial, "allow cases that no folder holds");
  cmd->add_flag("--quiet,-q", args->quiet, "no report");
  cmd->callback([args] {
    const std::vector<std::filesystem::path> shards(args->shards.begin(), args->shards.end());
    const MergeReport r = mergeSweeps(shards, args->out, args->partial);
    if (!args->quiet) {
      std::printf("sweep-merge: %zu of %zu cases from %zu folders into %s/results.csv\n", r.rows, r.case_count,
                  shards.size(), args->out.c_str());
    }
  });
}

}  // namespace pushsim::app
