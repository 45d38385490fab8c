#pragma once
// `pushsim plot CSV --out PNG --x COL --y COL[,COL...] [--y ...]`: line plots of a CSV's
// columns (a run's log.csv, a sweep's results) as a PNG, one panel per --y, without a
// plotting library (engine/log/plot_png.hpp). `--footsteps FILE` draws a run's planned
// footsteps (footsteps.csv) as sole outlines, for plots of y against x on the ground.
#include <CLI/CLI.hpp>

namespace pushsim::app {

void registerPlotCommand(CLI::App& app);

}  // namespace pushsim::app
