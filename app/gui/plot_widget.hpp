#pragma once
// A small time-series plot drawn with ImGui's ImDrawList (Debian's ImGui has no plot
// library): several lines over a shared time axis, auto-scaled, with a legend of the newest
// values (or of the values under the cursor) in a strip above the data area, so that it
// never hides a line. Long series are reduced to a min/max envelope per pixel column, so
// peaks survive and the cost is bounded by the plot's width.
#include <imgui.h>

#include <string>
#include <vector>

namespace pushsim::app {

struct PlotLine {
  std::string label;
  const std::vector<float>* y = nullptr;  // as long as the time vector; NaN breaks the line
  ImU32 color = IM_COL32(255, 255, 255, 255);
  const char* missing = "--";  // the legend's value where the sample is NaN ("no contact")
};

struct PlotStyle {
  float height = 110.0f;   // of the data area and its axis labels, below the legend [px]
  float window = 10.0f;    // time span shown, ending at the newest sample [s]
  bool include_zero = false;  // the y range always contains 0
  const char* unit = "";   // appended to the legend's values, e.g. "m"
};

/// Draws the plot in the current window, full width, and advances the layout.
void plotLines(const char* id, const std::vector<float>& t, const std::vector<PlotLine>& lines,
               const PlotStyle& style);

/// The y range [lo, hi] of the finite samples of `lines` at times within [t0, t1]; with no
/// finite sample, [-1, 1]; a flat series gets a margin. Exposed for tests.
void plotRange(const std::vector<float>& t, const std::vector<PlotLine>& lines, float t0, float t1,
               bool include_zero, float& lo, float& hi);

/// A legend entry's text: "label value unit", or "label missing" for a NaN sample, or the
/// label alone without a sample.
std::string legendText(const PlotLine& line, bool has_sample, float value, const char* unit);

/// Where a plot of width `width` puts its legend and its data, relative to its top-left
/// corner [px]: the entries (of the given text widths) flow in rows above the data area,
/// wrapping to the width, and the data area starts below the last row.
struct PlotLayout {
  std::vector<ImVec2> entry;   // top-left of each entry (marker, then text)
  float legend_height = 0.0f;  // the strip the rows take
  ImVec2 data_min, data_max;   // the data area
  float height = 0.0f;         // the whole widget: legend, data, time labels
};
PlotLayout plotLayout(float width, float data_height, const std::vector<float>& text_widths,
                      float line_height);

/// Widgets' horizontal room in the legend: the colour marker before the text and the gap
/// after an entry [px].
inline constexpr float kLegendMarker = 14.0f;
inline constexpr float kLegendGap = 12.0f;

}  // namespace pushsim::app
