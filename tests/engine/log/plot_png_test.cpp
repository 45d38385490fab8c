#include "engine/log/plot_png.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace pushsim::engine {
namespace {

constexpr Rgb kRed{220, 30, 30};
constexpr Rgb kBlue{30, 60, 220};

PlotSeries line(const std::string& label, Rgb color, double y0, double y1) {
  PlotSeries s;
  s.label = label;
  s.color = color;
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(0.1 * i);
    s.y.push_back(y0 + (y1 - y0) * i / 100.0);
  }
  return s;
}

FigureDef twoLines(bool legend) {
  LinePlotDef p;
  p.title = "two lines";
  p.x_label = "time [s]";
  p.y_label = "torque [N m]";
  p.legend = legend;
  p.series = {line("rising", kRed, 0.0, 10.0), line("falling", kBlue, 10.0, 0.0)};
  FigureDef f;
  f.title = "Figure";
  f.panels = {p};
  return f;
}

std::string errorOf(const FigureDef& f) {
  try {
    renderFigure(f);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

double luminance(Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(PlotPng, EachSeriesIsDrawnInItsColourWhereItsLineIs) {
  const FigureRender r = renderFigure(twoLines(false));
  ASSERT_EQ(r.panels.size(), 1u);
  const PlotArea& a = r.panels[0];
  for (double x : {1.0, 2.0, 3.5, 6.5, 8.0, 9.0}) {  // away from the crossing at x = 5
    const int px = static_cast<int>(std::lround(a.pixelX(x)));
    EXPECT_EQ(r.image.pixel(px, static_cast<int>(std::lround(a.pixelY(x)))), kRed) << x;
    EXPECT_EQ(r.image.pixel(px, static_cast<int>(std::lround(a.pixelY(10.0 - x)))), kBlue) << x;
    // and not far off the line: 20 px below the rising line is background or grid
    const Rgb off = r.image.pixel(px, static_cast<int>(std::lround(a.pixelY(x))) + 20);
    EXPECT_NE(off, kRed);
    EXPECT_NE(off, kBlue);
  }
}

TEST(PlotPng, FigureIsNotBlankAndHasTitleAndLegend) {
  const FigureRender r = renderFigure(twoLines(true));
  const PlotArea& a = r.panels[0];
  long dark = 0, coloured = 0, title_dark = 0;
  for (int y = 0; y < r.image.height; ++y) {
    for (int x = 0; x < r.image.width; ++x) {
      const Rgb c = r.image.pixel(x, y);
      if (c == kRed || c == kBlue) ++coloured;
      if (luminance(c) < 80) {
        ++dark;
        if (y < a.top - 30) ++title_dark;
      }
    }
  }
  EXPECT_GT(coloured, 1000);  // two lines of ~800 px, 2 px wide
  EXPECT_GT(dark, 2000);      // axes, ticks and text
  EXPECT_GT(title_dark, 50);  // the figure title
  // legend swatches: both colours appear right of the plot area, at its top, so the legend
  // covers no data
  bool red = false, blue = false;
  for (int y = a.top; y < a.top + 70; ++y) {
    for (int x = a.right + 2; x < r.image.width; ++x) {
      red = red || r.image.pixel(x, y) == kRed;
      blue = blue || r.image.pixel(x, y) == kBlue;
    }
  }
  EXPECT_TRUE(red);
  EXPECT_TRUE(blue);
  // without a legend the plot area is wider
  EXPECT_GT(renderFigure(twoLines(false)).panels[0].right, a.right + 50);
}

// every glyph is drawn whole: a title of four 8s has exactly four times the ink of one
TEST(PlotPng, TextIsDrawnWithoutTruncation) {
  auto titleInk = [](const std::string& title) {
    FigureDef f = twoLines(false);
    f.title = title;
    const FigureRender r = renderFigure(f);
    long ink = 0;
    for (int y = 0; y < r.panels[0].top - 30; ++y) {
      for (int x = 0; x < r.image.width; ++x) ink += luminance(r.image.pixel(x, y)) < 80;
    }
    return ink;
  };
  const long one = titleInk("8");
  EXPECT_GT(one, 50);
  EXPECT_EQ(titleInk("8888"), 4 * one);
  EXPECT_EQ(titleInk("0000000000"), 10 * titleInk("0"));
}

// a title too long for the image is drawn smaller instead of running off its edges
TEST(PlotPng, LongTitlesShrinkToFit) {
  FigureDef f = twoLines(false);
  f.width = 300;
  f.title = "a title much too long for three hundred pixels at the title size";
  const FigureRender r = renderFigure(f);
  bool left_edge_ink = false, right_edge_ink = false, ink = false;
  for (int y = 0; y < r.panels[0].top - 30; ++y) {
    left_edge_ink = left_edge_ink || luminance(r.image.pixel(0, y)) < 80;
    right_edge_ink = right_edge_ink || luminance(r.image.pixel(r.image.width - 1, y)) < 80;
    for (int x = 0; x < r.image.width; ++x) ink = ink || luminance(r.image.pixel(x, y)) < 80;
  }
  EXPECT_TRUE(ink);
  EXPECT_FALSE(left_edge_ink);
  EXPECT_FALSE(right_edge_ink);
}

TEST(PlotPng, FixedRangesClipTheDataToThePlotArea) {
  FigureDef f = twoLines(false);
  f.panels[0].y_range = std::pair{2.0, 4.0};
  f.panels[0].x_range = std::pair{2.0, 8.0};
  const FigureRender r = renderFigure(f);
  const PlotArea& a = r.panels[0];
  for (int y = 0; y < r.image.height; ++y) {
    for (int x = 0; x < r.image.width; ++x) {
      const Rgb c = r.image.pixel(x, y);
      if (c == kRed || c == kBlue) {
        ASSERT_TRUE(x >= a.left && x <= a.right && y >= a.top && y <= a.bottom) << x << "," << y;
      }
    }
  }
}

TEST(PlotPng, StackedPanelsGetSeparateAreas) {
  FigureDef f = twoLines(true);
  f.panels.push_back(f.panels[0]);
  f.panels[1].title = "second";
  const FigureRender r = renderFigure(f);
  ASSERT_EQ(r.panels.size(), 2u);
  EXPECT_LT(r.panels[0].bottom, r.panels[1].top);
  EXPECT_EQ(r.image.pixel(static_cast<int>(std::lround(r.panels[1].pixelX(2.0))),
                          static_cast<int>(std::lround(r.panels[1].pixelY(2.0)))),
            kRed);
}

TEST(PlotPng, BadLinePlotInputThrowsAClearMessage) {
  FigureDef f = twoLines(true);
  f.panels[0].series[1].y[7] = std::numeric_limits<double>::quiet_NaN();
  std::string e = errorOf(f);
  EXPECT_NE(e.find("'falling'"), std::string::npos) << e;
  EXPECT_NE(e.find("point 7 is not finite"), std::string::npos) << e;

  f = twoLines(true);
  f.panels[0].series[0].x.clear();
  f.panels[0].series[0].y.clear();
  e = errorOf(f);
  EXPECT_NE(e.find("'rising': has no points"), std::string::npos) << e;

  f = twoLines(true);
  f.panels[0].series[0].y.pop_back();
  EXPECT_NE(errorOf(f).find("x has 101 values but y has 100"), std::string::npos);

  f = twoLines(true);
  f.panels[0].series.clear();
  EXPECT_NE(errorOf(f).find("has no series"), std::string::npos);

  f = twoLines(true);
  f.panels[0].y_range = std::pair{1.0, 1.0};
  EXPECT_NE(errorOf(f).find("y_range"), std::string::npos);

  f = twoLines(true);
  f.panels.clear();
  EXPECT_NE(errorOf(f).find("no panels"), std::string::npos);

  f = twoLines(true);
  f.height = 200;
  f.panels.push_back(f.panels[0]);
  EXPECT_NE(errorOf(f).find("per panel"), std::string::npos);
}

TEST(PlotPng, ColourMapsAreMonotone) {
  EXPECT_EQ(colorMapRgb(ColorMap::Diverging, 0.0), (Rgb{0, 0, 255}));
  EXPECT_EQ(colorMapRgb(ColorMap::Diverging, 0.5), (Rgb{255, 255, 255}));
  EXPECT_EQ(colorMapRgb(ColorMap::Diverging, 1.0), (Rgb{255, 0, 0}));
  for (int k = 1; k <= 100; ++k) {
    const Rgb a = colorMapRgb(ColorMap::Diverging, (k - 1) / 100.0);
    const Rgb b = colorMapRgb(ColorMap::Diverging, k / 100.0);
    EXPECT_GT(b.r - b.b, a.r - a.b) << k;
    EXPECT_GT(luminance(colorMapRgb(ColorMap::Sequential, k / 100.0)),
              luminance(colorMapRgb(ColorMap::Sequential, (k - 1) / 100.0)))
        << k;
  }
}

TEST(PlotPng, HeatmapCellColoursAreMonotoneInValue) {
  for (ColorMap map : {ColorMap::Diverging, ColorMap::Sequential}) {
    HeatmapDef def;
    def.title = "gains";
    def.color_map = map;
    def.values.resize(4, 6);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 6; ++j) def.values(i, j) = -300.0 + 25.0 * (6 * i + j);
    }
    def.row_groups = {{"left leg", 2}, {"right leg", 2}};
    def.col_groups = {{"left leg", 3}, {"right leg", 2}, {"base", 1}};
    def.colorbar_label = "gain";
    def.row_axis_label = "torque";
    def.col_axis_label = "state";
    const HeatmapRender r = renderHeatmap(def);
    double previous = -1e9;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 6; ++j) {
        const Rgb c = r.image.pixel(r.left + j * r.cell_width + r.cell_width / 2,
                                    r.top + i * r.cell_height + r.cell_height / 2);
        EXPECT_EQ(c, colorMapRgb(map, (def.values(i, j) - r.value_min) / (r.value_max - r.value_min)));
        const double key = map == ColorMap::Diverging ? c.r - c.b : luminance(c);
        EXPECT_GT(key, previous) << i << "," << j;
        previous = key;
      }
    }
    if (map == ColorMap::Diverging) {
      EXPECT_EQ(r.value_max, 300.0);  // symmetric about zero
      EXPECT_EQ(r.value_min, -300.0);
    }
    // the separator between the left- and right-leg columns is drawn dark
    const Rgb sep = r.image.pixel(r.left + 3 * r.cell_width, r.top + r.cell_height / 2);
    EXPECT_LT(luminance(sep), 80);
  }
}

TEST(PlotPng, BadHeatmapInputThrowsAClearMessage) {
  HeatmapDef def;
  def.values = Eigen::MatrixXd::Ones(3, 3);
  def.values(1, 2) = std::numeric_limits<double>::infinity();
  try {
    renderHeatmap(def);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("entry (1, 2) is not finite"), std::string::npos) << e.what();
  }
  def.values = Eigen::MatrixXd::Ones(3, 3);
  def.col_groups = {{"a", 1}, {"b", 1}};
  try {
    renderHeatmap(def);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("column group counts add up to 2, the matrix has 3"),
              std::string::npos)
        << e.what();
  }
  def.col_groups.clear();
  def.values.resize(0, 0);
  EXPECT_THROW(renderHeatmap(def), std::invalid_argument);
  def.values = Eigen::MatrixXd::Ones(2000, 3);
  EXPECT_THROW(renderHeatmap(def), std::invalid_argument);
}

TEST(PlotPng, PngRoundTripsThroughADecoder) {
  const FigureRender r = renderFigure(twoLines(true));
  const std::string png = encodePlotPng(r.image);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  int w = 0, h = 0, comp = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                              static_cast<int>(png.size()), &w, &h, &comp, 3);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, r.image.width);
  EXPECT_EQ(h, r.image.height);
  EXPECT_TRUE(std::equal(r.image.rgb.begin(), r.image.rgb.end(), data));
  stbi_image_free(data);

  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / "plot_png_test.png";
  writePlotPng(path, r.image);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  EXPECT_EQ(bytes.str(), png);
  std::filesystem::remove(path);

  PlotImage broken;
  broken.width = 4;
  broken.height = 4;
  EXPECT_THROW(encodePlotPng(broken), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
