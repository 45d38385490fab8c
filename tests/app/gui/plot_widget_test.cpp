#include "app/gui/plot_widget.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/app/gui/headless_imgui.hpp"

namespace pushsim::app {
namespace {

bool overlaps(ImVec2 a0, ImVec2 a1, ImVec2 b0, ImVec2 b1) {
  return a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y;
}

// the legend's entries lie above the data area, inside the widget, and never on each other
TEST(PlotWidget, TheLegendFlowsInRowsAboveTheDataArea) {
  const float line = 13.0f;
  for (const float width : {430.0f, 250.0f, 140.0f}) {
    const std::vector<float> texts = {90.0f, 120.0f, 70.0f, 150.0f, 60.0f};
    const PlotLayout l = plotLayout(width, 100.0f, texts, line);
    ASSERT_EQ(l.entry.size(), texts.size());
    EXPECT_NEAR(l.height, l.legend_height + 100.0f, 1e-4f);
    EXPECT_GT(l.data_max.y - l.data_min.y, 50.0f);
    for (std::size_t i = 0; i < texts.size(); ++i) {
      const ImVec2 e0 = l.entry[i];
      const ImVec2 e1(e0.x + kLegendMarker + texts[i], e0.y + line);
      EXPECT_LE(e1.y, l.data_min.y) << "entry " << i << " reaches into the data area, width " << width;
      EXPECT_FALSE(overlaps(e0, e1, l.data_min, l.data_max));
      // within the widget's width, unless the entry alone is wider than a row
      if (kLegendMarker + texts[i] < width - 48.0f) {
        EXPECT_LE(e1.x, width) << i << " at width " << width;
      }
      for (std::size_t j = 0; j < i; ++j) {
        const ImVec2 f0 = l.entry[j];
        const ImVec2 f1(f0.x + kLegendMarker + texts[j], f0.y + line);
        EXPECT_FALSE(overlaps(e0, e1, f0, f1)) << i << " and " << j << " at width " << width;
      }
    }
  }
  // wide enough: one row; narrow: more rows and a taller strip
  EXPECT_EQ(plotLayout(1000.0f, 100.0f, {90.0f, 120.0f}, line).entry[1].y, 0.0f);
  EXPECT_GT(plotLayout(200.0f, 100.0f, {90.0f, 120.0f}, line).entry[1].y, 0.0f);
  EXPECT_EQ(plotLayout(300.0f, 100.0f, {}, line).legend_height, 0.0f);
}

TEST(PlotWidget, LegendValuesAreShortAndSayWhenMissing) {
  const std::vector<float> y = {0.45f};
  PlotLine zmp{"ZMP", &y, IM_COL32(255, 0, 0, 255), "no contact"};
  EXPECT_EQ(legendText(zmp, true, 0.45f, "m"), "ZMP 0.45 m");
  EXPECT_EQ(legendText(zmp, true, std::nanf(""), "m"), "ZMP no contact");
  EXPECT_EQ(legendText(zmp, false, 0.0f, "m"), "ZMP");
  PlotLine force{"l foot", &y};
  EXPECT_EQ(legendText(force, true, std::nanf(""), "N"), "l foot --");
  EXPECT_EQ(legendText(force, true, 412.25f, "N"), "l foot 412 N");
}

// drawn in a window: the legend's text and markers (textured quads in the line's colour) lie
// above the plot's dark background, which frames the data area; the line itself (untextured,
// 1.5 px thick) lies on it
TEST(PlotWidget, DrawnLegendStaysAboveTheDataArea) {
  testing::HeadlessImGui gui(800.0f, 600.0f);
  std::vector<float> t, a, b;
  for (int i = 0; i < 500; ++i) {
    t.push_back(0.02f * static_cast<float>(i));
    a.push_back(std::sin(0.05f * static_cast<float>(i)));
    b.push_back(i > 400 ? std::nanf("") : std::cos(0.05f * static_cast<float>(i)));
  }
  PlotStyle style;
  style.unit = "m";
  const ImU32 yellow = IM_COL32(255, 210, 40, 255);
  for (const float width : {300.0f, 160.0f}) {
    ImDrawList* dl = nullptr;
    for (int frame = 0; frame < 2; ++frame) {
      gui.newFrame();
      ImGui::SetNextWindowPos(ImVec2(10, 10));
      ImGui::SetNextWindowSize(ImVec2(width, 300));
      ImGui::Begin(width > 200.0f ? "wide" : "narrow");
      plotLines("p", t, {{"CoM", &a, yellow}, {"ZMP", &b, IM_COL32(240, 70, 60, 255), "no contact"}}, style);
      dl = ImGui::GetWindowDrawList();
      ImGui::End();
      gui.endFrame();
    }
    ASSERT_NE(dl, nullptr);
    const ImVec2 white = ImGui::GetIO().Fonts->TexUvWhitePixel;
    float background_top = 1e9f;
    float legend_bottom = -1e9f;
    float line_top = 1e9f;
    int legend_vertices = 0;
    for (const ImDrawVert& p : dl->VtxBuffer) {
      if (p.col == IM_COL32(20, 22, 28, 235)) background_top = std::min(background_top, p.pos.y);
      if (p.col != yellow) continue;
      const bool textured = std::abs(p.uv.x - white.x) > 1e-6f || std::abs(p.uv.y - white.y) > 1e-6f;
      if (textured) {
        legend_bottom = std::max(legend_bottom, p.pos.y);
        ++legend_vertices;
      } else {
        line_top = std::min(line_top, p.pos.y);
      }
    }
    ASSERT_LT(background_top, 1e9f) << "no plot background drawn";
    ASSERT_GT(legend_vertices, 4 * 3) << "no legend text drawn";  // "CoM" and a value
    EXPECT_LE(legend_bottom, background_top + 1e-3f) << "window width " << width;
    EXPECT_GT(line_top, background_top) << "the line is drawn on the plot";
  }
}

}  // namespace
}  // namespace pushsim::app
