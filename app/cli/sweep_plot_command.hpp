#pragma once
// `pushsim sweep-plot RESULTS.csv --out DIR`: a sweep's capture region, its figure over the
// push time (thesis Fig. 5.6 layout) and heatmaps over two axes, as PNGs (app/sweep/sweep_plots).
#include <CLI/CLI.hpp>

namespace pushsim::app {

void registerSweepPlotCommand(CLI::App& app);

}  // namespace pushsim::app
