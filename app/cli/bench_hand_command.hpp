#pragma once
// `pushsim bench-hand`: the QP1 / QP2 benchmark of thesis sec. 5.4.1
// (control/hand/hand_benchmark.hpp documents how the cases are sampled).
#include <CLI/CLI.hpp>

namespace pushsim::app {

/// Adds `bench-hand` with --cases, --seed, --threads, --csv and the sampling options
/// --kappa, --fn-max, --dz-max-x, --dz-max-y, --slack-max, --max-tilt-deg. Bad
/// values throw CLI::ParseError or std::invalid_argument from the callback, which `pushsim`
/// maps to exit code 2.
void registerBenchHandCommand(CLI::App& app);

}  // namespace pushsim::app
