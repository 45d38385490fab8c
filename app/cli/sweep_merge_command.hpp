#pragma once
// `pushsim sweep-merge DIR... --out DIR`: shards' results in one results.csv, by case id.
#include <CLI/CLI.hpp>

namespace pushsim::app {

void registerSweepMergeCommand(CLI::App& app);

}  // namespace pushsim::app
