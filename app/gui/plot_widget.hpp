#pragma once
// A small time-series plot drawn with ImGui's ImDrawList (Debian's ImGui has no plot
// library): several lines over a shared time axis, auto-scaled, with a legend of the newest
// values and a cursor readout. Long series are reduced to a min/max envelope per pixel
// column, so peaks survive and the cost is bounded by the plot's width.
#include <imgui.h>

#include <string>
#include <vector>

namespace pushsim::app {

struct PlotLine {
  std::string label;
  const std::vector<float>* y = nullptr;  // as long as the time vector; NaN breaks the line
  ImU32 color = IM_COL32(255, 255, 255, 255);
};

struct PlotStyle {
  float height = 110.0f;   // [px]
  float window = 10.0f;    // time span shown, ending at the newest sample [s]
  bool include_zero = false;  // the y range always contains 0
  const char* unit = "";   // appended to tick labels and the legend
};

/// Draws the plot in the current window, full width, and advances the layout.
void plotLines(const char* id, const std::vector<float>& t, const std::vector<PlotLine>& lines,
               const PlotStyle& style);

/// The y range [lo, hi] of the finite samples of `lines` at times within [t0, t1]; with no
/// finite sample, [-1, 1]; a flat series gets a margin. Exposed for tests.
void plotRange(const std::vector<float>& t, const std::vector<PlotLine>& lines, float t0, float t1,
               bool include_zero, float& lo, float& hi);

}  // namespace pushsim::app
