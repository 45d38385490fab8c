#include "app/gui/plot_widget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/gui/number_format.hpp"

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

// the room left of the data area for the y tick labels, below it for the time labels [px]
constexpr float kLeftAxis = 44.0f;
constexpr float kBottomAxis = 14.0f;
constexpr float kPad = 4.0f;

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

std::string legendText(const PlotLine& line, bool has_sample, float value, const char* unit) {
  if (!has_sample) return line.label;
  const char* missing = line.missing != nullptr ? line.missing : "--";
  return line.label + " " + formatQuantity(value, unit != nullptr ? unit : "", missing);
}

PlotLayout plotLayout(float width, float data_height, const std::vector<float>& text_widths,
                      float line_height) {
  PlotLayout out;
  // entries flow left to right, wrapping before the right edge; an entry wider than a row
  // gets a row of its own
  const float x0 = kPad;
  const float x1 = width - kPad;
  float x = x0;
  float y = 0.0f;
  for (const float w : text_widths) {
    const float entry = kLegendMarker + w;
    if (x > x0 && x + entry > x1) {
      x = x0;
      y += line_height;
    }
    out.entry.emplace_back(x, y);
    x += entry + kLegendGap;
  }
  out.legend_height = text_widths.empty() ? 0.0f : y + line_height + 2.0f;
  out.data_min = ImVec2(kLeftAxis, out.legend_height + kPad);
  out.data_max = ImVec2(width - kPad, out.legend_height + data_height - kBottomAxis);
  out.height = out.legend_height + data_height;
  return out;
}

void plotLines(const char* id, const std::vector<float>& t, const std::vector<PlotLine>& lines,
               const PlotStyle& style) {
  ImGui::PushID(id);
  const float width = std::max(120.0f, ImGui::GetContentRegionAvail().x);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();

  // until the history fills the window, it grows from the left edge
  const float t1 = t.empty() ? style.window : std::max(t.back(), t.front() + style.window);
  const float t0 = t1 - style.window;

  // the legend's sample: the newest, or the one under the cursor (known only once the
  // layout is, so the cursor's time comes from last frame's layout: the same unless the
  // legend's rows changed)
  const ImGuiID hover_id = ImGui::GetID("hover_x");
  ImGuiStorage* storage = ImGui::GetStateStorage();
  std::size_t at = t.empty() ? 0 : t.size() - 1;
  const float hover_x = storage->GetFloat(hover_id, -1.0f);
  if (hover_x >= 0.0f && !t.empty()) {
    const float tm = t0 + hover_x * (t1 - t0);
    at = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), tm) - t.begin());
    at = std::min(at, t.size() - 1);
  }
  std::vector<std::string> texts;
  std::vector<float> widths;
  for (const PlotLine& line : lines) {
    const bool has = line.y != nullptr && at < line.y->size() && at < t.size();
    texts.push_back(legendText(line, has, has ? (*line.y)[at] : 0.0f, style.unit));
  }
  // the time of the values shown, always there so that hovering does not move the rows
  if (!t.empty()) {
    char label[48];
    std::snprintf(label, sizeof(label), "t = %.2f s", t[at]);
    texts.emplace_back(label);
  }
  // an entry takes at least the room of a typical value, so that the rows do not change as
  // the values do
  for (std::size_t i = 0; i < texts.size(); ++i) {
    float w = ImGui::CalcTextSize(texts[i].c_str()).x;
    if (i < lines.size()) {
      const std::string typical = lines[i].label + " -0.000 " + style.unit;
      w = std::max(w, ImGui::CalcTextSize(typical.c_str()).x);
    }
    widths.push_back(w);
  }
  const PlotLayout layout = plotLayout(width, style.height, widths, ImGui::GetTextLineHeight());

  const ImVec2 size(width, layout.height);
  ImGui::InvisibleButton("plot", size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  const ImVec2 a(p0.x + layout.data_min.x, p0.y + layout.data_min.y);
  const ImVec2 b(p0.x + layout.data_max.x, p0.y + layout.data_max.y);
  dl->AddRectFilled(ImVec2(p0.x, p0.y + layout.legend_height), p1, IM_COL32(20, 22, 28, 235), 3.0f);
  dl->AddRect(ImVec2(p0.x, p0.y + layout.legend_height), p1, IM_COL32(80, 84, 96, 255), 3.0f);
  const float mouse_x = ImGui::GetIO().MousePos.x;
  const bool over_data = hovered && mouse_x >= a.x && mouse_x <= b.x;
  storage->SetFloat(hover_id, over_data ? (mouse_x - a.x) / (b.x - a.x) : -1.0f);

  float lo = 0.0f;
  float hi = 0.0f;
  plotRange(t, lines, t0, t1, style.include_zero, lo, hi);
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
  if (hover_x >= 0.0f && !t.empty()) {
    const float xx = px(t[at]);
    dl->AddLine(ImVec2(xx, a.y), ImVec2(xx, b.y), IM_COL32(230, 230, 230, 120));
  }
  dl->PopClipRect();

  // the legend, above the data: a colour marker, then the entry's text
  const float line_h = ImGui::GetTextLineHeight();
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const ImVec2 e(p0.x + layout.entry[i].x, p0.y + layout.entry[i].y);
    const bool is_line = i < lines.size();
    const ImU32 color = is_line ? lines[i].color : IM_COL32(220, 220, 220, 255);
    if (is_line) {
      dl->AddLine(ImVec2(e.x, e.y + 0.5f * line_h), ImVec2(e.x + kLegendMarker - 4.0f, e.y + 0.5f * line_h),
                  color, 2.0f);
    }
    dl->AddText(ImVec2(e.x + kLegendMarker, e.y), color, texts[i].c_str());
  }
  ImGui::PopID();
}

}  // namespace pushsim::app
