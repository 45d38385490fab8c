#pragma once
// `pushsim sweep SPEC.yaml --out DIR [--jobs N] [--shard I/N] [--resume]`: the cases of a
// sweep spec (app/sweep/), run on N threads, one shard of them if asked.
#include <CLI/CLI.hpp>

namespace pushsim::app {

void registerSweepCommand(CLI::App& app);

}  // namespace pushsim::app
