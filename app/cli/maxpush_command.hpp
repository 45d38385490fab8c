#pragma once
// `pushsim maxpush`: the largest impulse a controller recovers from without stepping, per
// push direction (the search is app/runner/max_push_search.hpp).
#include <CLI/CLI.hpp>

namespace pushsim::app {

/// Adds `maxpush SCENARIO --dir x|-x|y|-y|all ... --duration 0.1 [--controller TYPE]
/// [--out CSV]`.
void registerMaxPushCommand(CLI::App& app);

}  // namespace pushsim::app
