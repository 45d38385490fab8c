#pragma once
#include <CLI/CLI.hpp>

namespace pushsim::app {

/// Adds every `pushsim` subcommand to the app.
void registerCommands(CLI::App& app);

}  // namespace pushsim::app
