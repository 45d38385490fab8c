#include "app/gui/heatmap_widget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pushsim::app {

ImU32 heatmapColor(double value, double limit, const HeatmapStyle& style) {
  double s = 0.0;
  if (limit > 0.0 && std::isfinite(value)) {
    if (style.log_scale) {
      const double f = std::max(style.floor, 1e-12);
      s = std::log10(1.0 + std::abs(value) / f) / std::log10(1.0 + limit / f);
    } else {
      s = std::abs(value) / limit;
    }
  }
  s = std::clamp(s, 0.0, 1.0);
  // white to red for positive entries, white to blue for negative ones
  const auto fade = [s](double full) { return static_cast<int>(255.0 * (1.0 - s) + full * s); };
  if (!std::isfinite(value)) return IM_COL32(255, 0, 255, 255);
  if (value >= 0.0) return IM_COL32(fade(200.0), fade(30.0), fade(30.0), 255);
  return IM_COL32(fade(30.0), fade(70.0), fade(200.0), 255);
}

void heatmap(const char* id, const Eigen::MatrixXd& m, const std::vector<std::string>& row_names,
             const std::vector<std::string>& col_names, const std::vector<int>& row_breaks,
             const std::vector<int>& col_breaks, const HeatmapStyle& style) {
  ImGui::PushID(id);
  const int rows = static_cast<int>(m.rows());
  const int cols = static_cast<int>(m.cols());
  if (rows == 0 || cols == 0) {
    ImGui::TextUnformatted("(empty matrix)");
    ImGui::PopID();
    return;
  }
  const float avail = ImGui::GetContentRegionAvail().x;
  const float cell = std::max(2.0f, std::min(style.cell, avail / static_cast<float>(cols)));
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 size(cell * cols, cell * rows);
  ImGui::InvisibleButton("map", size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const double limit = m.cwiseAbs().maxCoeff();
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const ImVec2 a(p0.x + c * cell, p0.y + r * cell);
      dl->AddRectFilled(a, ImVec2(a.x + cell, a.y + cell), heatmapColor(m(r, c), limit, style));
    }
  }
  for (const int r : row_breaks) {
    if (r <= 0 || r >= rows) continue;
    dl->AddLine(ImVec2(p0.x, p0.y + r * cell), ImVec2(p0.x + size.x, p0.y + r * cell),
                IM_COL32(40, 40, 40, 255));
  }
  for (const int c : col_breaks) {
    if (c <= 0 || c >= cols) continue;
    dl->AddLine(ImVec2(p0.x + c * cell, p0.y), ImVec2(p0.x + c * cell, p0.y + size.y),
                IM_COL32(40, 40, 40, 255));
  }
  dl->AddRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(40, 40, 40, 255));
  if (ImGui::IsItemHovered()) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const int c = std::clamp(static_cast<int>((mouse.x - p0.x) / cell), 0, cols - 1);
    const int r = std::clamp(static_cast<int>((mouse.y - p0.y) / cell), 0, rows - 1);
    const char* rn = r < static_cast<int>(row_names.size()) ? row_names[r].c_str() : "";
    const char* cn = c < static_cast<int>(col_names.size()) ? col_names[c].c_str() : "";
    ImGui::SetTooltip("K[%d, %d] = %.4g\nrow: %s\ncolumn: %s", r, c, m(r, c), rn, cn);
  }
  ImGui::Text("max |K| = %.4g, Frobenius norm = %.4g", limit, m.norm());
  ImGui::PopID();
}

}  // namespace pushsim::app
