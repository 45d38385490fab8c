#pragma once
// The figures of a sweep's results.csv, drawn with engine/log/plot_png:
//  - capture region: the largest impulse recovered per push direction, as a closed curve in
//    the ground plane (impulse along x and y [N s]), one curve per group (e.g. controller);
//  - a figure over one axis in the layout of thesis Fig. 5.6: the value against the push
//    time (or any numeric axis), one curve per group (variant);
//  - a heatmap of the value over two axes (e.g. R x Q_com -> largest impulse).
// Rows with an empty value (a case that errored) are left out; rows that share a point
// (axes not plotted) are averaged, and the title says so.
#include <string>

#include "app/sweep/results_table.hpp"
#include "engine/log/plot_png.hpp"

namespace pushsim::app {

struct SweepPlotDef {
  std::string value = "impulse_recovered";  // the column plotted
  std::string group;                        // one curve per value of this column; empty: one
  int width = 900;                          // [px]
  int height = 800;                         // [px]
};

/// Each returns the image and where its data lands (for tests and annotations).
/// `direction` holds angles in the ground plane [deg] or 3D vectors "[x, y, z]".
/// @throws std::invalid_argument naming the file and column for a missing column, a
///   direction that is not one, or no row to plot.
engine::FigureRender captureRegionPlot(const ResultsTable& t, const std::string& direction, const SweepPlotDef& def);

/// The value against the numeric column `x`. @throws std::invalid_argument as above.
engine::FigureRender versusPlot(const ResultsTable& t, const std::string& x, const SweepPlotDef& def);

/// The value over columns `x` (heatmap columns) and `y` (rows), their distinct values in
/// ascending order (numbers) or in order of appearance (text).
/// @throws std::invalid_argument as above, or when a combination has no row.
engine::HeatmapRender heatmapPlot(const ResultsTable& t, const std::string& x, const std::string& y,
                              const SweepPlotDef& def);

}  // namespace pushsim::app
