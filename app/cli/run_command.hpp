#pragma once
#include <CLI/CLI.hpp>

namespace pushsim::app {

/// `pushsim run SCENARIO --out DIR`: a headless run writing log.csv and summary.json.
void registerRunCommand(CLI::App& app);

}  // namespace pushsim::app
