#pragma once
#include <CLI/CLI.hpp>

namespace pushsim::app {

/// `pushsim screenshot SCENARIO --at T --out PNG`: simulates to time T and renders one frame.
void registerScreenshotCommand(CLI::App& app);

}  // namespace pushsim::app
