#pragma once
// A matrix as a heatmap on ImGui's ImDrawList: a diverging colour map (blue negative, white
// zero, red positive), group separators, and the entry under the mouse in a tooltip. Used
// for the gain matrix K (thesis Fig. 4.2 shows it the same way).
#include <imgui.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace pushsim::app {

struct HeatmapStyle {
  float cell = 6.0f;        // cell size [px]; shrunk to fit the available width
  bool log_scale = false;   // colour by sign(x) log10(1 + |x| / floor) instead of linearly
  double floor = 1.0;       // log scale: entries below this are near white
};

/// The colour of `value` on a scale whose extreme is `limit` (> 0).
ImU32 heatmapColor(double value, double limit, const HeatmapStyle& style);

/// Draws `m` in the current window. Rows and columns are labelled by `row_names` and
/// `col_names` (tooltips), with separator lines before the listed rows and columns.
void heatmap(const char* id, const Eigen::MatrixXd& m, const std::vector<std::string>& row_names,
             const std::vector<std::string>& col_names, const std::vector<int>& row_breaks,
             const std::vector<int>& col_breaks, const HeatmapStyle& style);

}  // namespace pushsim::app
