#include "app/gui/plot_widget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pushsim::app {
namespace {

// a "nice" tick step near span / count: 1, 2 or 5 times a power of ten
float niceStep(float span, int count) {
  const float raw = span / static_cast<float>(count);
  const float p = std::pow(10.0f, std::floor(std::log10(raw)));
  for (const float m : {1.0f, 2.0f, 5.0f}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0f * p;
}

}  // namespace

void plotRange(const std::vector<float>& t, const std::vector<PlotLine>& lines, float t0, float t1,
               bool include_zero, float& lo, float& hi) {
  lo = std::numeric_limits<float>::infinity();
  hi = -lo;
  for (const PlotLine& line : lines) {
    if (line.y == nullptr) continue;
    const std::size_t n = std::min(t.size(), line.y->size());
    for (std::size_t i = 0; i < n; ++i) {
      const float v = (*line.y)[i];
      if (t[i] < t0 || t[i] > t1 || !std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) {
    lo = -1.0f;
    hi = 1.0f;
  }
  if (include_zero) {
    lo = std::min(lo, 0.0f);
    hi = std::max(hi, 0.0f);
  }
  const float span = hi - lo;
  const float margin = span > 1e-6f * std::max(1.0f, std::abs(hi)) ? 0.08f * span
                                                                   : 0.05f * std::max(1.0f, std::abs(hi));
  lo -= margin;
  hi += margin;
}

void plotLines(const char* id, const std::vector<float>& t, const std::vector<PlotLine>& lines,
               const PlotStyle& style) {
  ImGui::PushID(id);
  const float width = std::max(60.0f, ImGui::GetContentRegionAvail().x);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 size(width, style.height);
  ImGui::InvisibleButton("plot", size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  dl->AddRectFilled(p0, p1, IM_COL32(20, 22, 28, 235), 3.0f);
  dl->AddRect(p0, p1, IM_COL32(80, 84, 96, 255), 3.0f);

  // until the history fills the window, it grows from the left edge
  const float t1 = t.empty() ? style.window : std::max(t.back(), t.front() + style.window);
  const float t0 = t1 - style.window;
  float lo = 0.0f;
  float hi = 0.0f;
  plotRange(t, lines, t0, t1, style.include_zero, lo, hi);

  // the data area leaves room for the tick labels on the left
  const float left = 44.0f;
  const ImVec2 a(p0.x + left, p0.y + 4.0f);
  const ImVec2 b(p1.x - 4.0f, p1.y - 14.0f);
  auto px = [&](float x) { return a.x + (x - t0) / (t1 - t0) * (b.x - a.x); };
  auto py = [&](float y) { return b.y - (y - lo) / (hi - lo) * (b.y - a.y); };

  // grid and labels
  char label[48];
  const float ystep = niceStep(hi - lo, 3);
  for (float y = std::ceil(lo / ystep) * ystep; y <= hi; y += ystep) {
    const float yy = py(y);
    dl->AddLine(ImVec2(a.x, yy), ImVec2(b.x, yy), IM_COL32(60, 64, 74, 255));
    std::snprintf(label, sizeof(label), "%.3g", std::abs(y) < 1e-3f * ystep ? 0.0f : y);
    dl->AddText(ImVec2(p0.x + 3.0f, yy - 7.0f), IM_COL32(170, 174, 186, 255), label);
  }
  const float tstep = niceStep(t1 - t0, 5);
  for (float x = std::ceil(t0 / tstep) * tstep; x <= t1; x += tstep) {
    const float xx = px(x);
    dl->AddLine(ImVec2(xx, a.y), ImVec2(xx, b.y), IM_COL32(45, 48, 56, 255));
    std::snprintf(label, sizeof(label), "%.4g", x);
    dl->AddText(ImVec2(xx - 8.0f, b.y + 1.0f), IM_COL32(150, 154, 166, 255), label);
  }
  if (lo < 0.0f && hi > 0.0f) {
    dl->AddLine(ImVec2(a.x, py(0.0f)), ImVec2(b.x, py(0.0f)), IM_COL32(110, 114, 126, 255));
  }

  // lines: a min/max envelope per pixel column, broken at NaN
  dl->PushClipRect(a, b, true);
  const int columns = std::max(1, static_cast<int>(b.x - a.x));
  std::vector<ImVec2> points;
  points.reserve(static_cast<std::size_t>(2 * columns + 2));
  for (const PlotLine& line : lines) {
    if (line.y == nullptr) continue;
    const std::size_t n = std::min(t.size(), line.y->size());
    points.clear();
    int column = -1;
    float cmin = 0.0f;
    float cmax = 0.0f;
    auto flushColumn = [&]() {
      if (column < 0) return;
      const float x = a.x + static_cast<float>(column) + 0.5f;
      points.emplace_back(x, py(cmax));
      if (cmin != cmax) points.emplace_back(x, py(cmin));
    };
    auto flushLine = [&]() {
      flushColumn();
      column = -1;
      if (points.size() >= 2) {
        dl->AddPolyline(points.data(), static_cast<int>(points.size()), line.color, 0, 1.5f);
      }
      points.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (t[i] < t0) continue;
      const float v = (*line.y)[i];
      if (!std::isfinite(v)) {
        flushLine();
        continue;
      }
      const int c = std::clamp(static_cast<int>(px(t[i]) - a.x), 0, columns - 1);
      if (c != column) {
        flushColumn();
        column = c;
        cmin = cmax = v;
      } else {
        cmin = std::min(cmin, v);
        cmax = std::max(cmax, v);
      }
    }
    flushLine();
  }
  dl->PopClipRect();

  // legend with the newest values, or the values under the cursor
  std::size_t at = t.empty() ? 0 : t.size() - 1;
  if (hovered && !t.empty()) {
    const float tm = t0 + (ImGui::GetIO().MousePos.x - a.x) / (b.x - a.x) * (t1 - t0);
    at = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), tm) - t.begin());
    at = std::min(at, t.size() - 1);
    const float xx = px(t[at]);
    dl->AddLine(ImVec2(xx, a.y), ImVec2(xx, b.y), IM_COL32(230, 230, 230, 120));
  }
  float lx = a.x + 6.0f;
  for (const PlotLine& line : lines) {
    const bool has = line.y != nullptr && at < line.y->size() && at < t.size();
    std::snprintf(label, sizeof(label), has ? "%s %.3g%s" : "%s", line.label.c_str(),
                  has ? (*line.y)[at] : 0.0f, style.unit);
    dl->AddText(ImVec2(lx, a.y + 1.0f), line.color, label);
    lx += ImGui::CalcTextSize(label).x + 10.0f;
  }
  if (hovered && !t.empty()) {
    std::snprintf(label, sizeof(label), "t = %.3f s", t[at]);
    dl->AddText(ImVec2(b.x - ImGui::CalcTextSize(label).x - 4.0f, b.y - 15.0f),
                IM_COL32(220, 220, 220, 255), label);
  }
  ImGui::PopID();
}

}  // namespace pushsim::app
