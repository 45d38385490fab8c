// The sweep figures put each result where its numbers say: checked at the pixels.
#include "app/sweep/sweep_plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using testing::TempDir;

const engine::Rgb kFirst{31, 119, 180};  // the palette's first colour
const engine::Rgb kSecond{214, 39, 40};

// whether a pixel of `color` lies within 2 px of (x, y)
bool colorNear(const engine::PlotImage& image, double x, double y, engine::Rgb color) {
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const int px = static_cast<int>(std::lround(x)) + dx, py = static_cast<int>(std::lround(y)) + dy;
      if (px >= 0 && py >= 0 && px < image.width && py < image.height && image.pixel(px, py) == color) return true;
    }
  }
  return false;
}

ResultsTable table(const TempDir& dir, const std::string& csv) {
  return readResultsTable(dir.write("results.csv", csv));
}

TEST(SweepPlots, TheCaptureRegionIsDrawnAtEachDirectionsImpulse) {
  const TempDir dir;
  // 10 N s along +-x, 20 N s along +-y (a lateral push is caught better), 5 N s for group b
  const ResultsTable t = table(dir,
      "case,controller,push.direction,outcome,impulse_recovered,wall_time\n"
      "0,a,0,bracketed,10,1\n1,a,90,bracketed,20,1\n2,a,180,bracketed,10,1\n3,a,270,bracketed,20,1\n"
      "4,b,\"[1, 0, 0]\",bracketed,5,1\n5,b,\"[0, 1, 0]\",bracketed,5,1\n6,b,\"[-1, 0, 0]\",bracketed,5,1\n"
      "7,b,\"[0, -1, 0]\",bracketed,5,1\n8,b,0,error,,1\n");
  SweepPlotDef def;
  def.group = "controller";
  const engine::FigureRender r = captureRegionPlot(t, "push.direction", def);
  const engine::PlotArea& a = r.panels.at(0);
  // equal scales: a circle is round
  EXPECT_NEAR(a.right - a.left, a.bottom - a.top, 2);
  EXPECT_TRUE(colorNear(r.image, a.pixelX(10.0), a.pixelY(0.0), kFirst));
  EXPECT_TRUE(colorNear(r.image, a.pixelX(0.0), a.pixelY(20.0), kFirst));
  EXPECT_TRUE(colorNear(r.image, a.pixelX(0.0), a.pixelY(-20.0), kFirst));
  EXPECT_FALSE(colorNear(r.image, a.pixelX(20.0), a.pixelY(0.0), kFirst));
  EXPECT_TRUE(colorNear(r.image, a.pixelX(-5.0), a.pixelY(0.0), kSecond));
  EXPECT_FALSE(colorNear(r.image, a.pixelX(-10.0), a.pixelY(0.0), kSecond));
}

TEST(SweepPlots, AFigureOverPushTimeAveragesTheOtherAxes) {
  const TempDir dir;
  const ResultsTable t = table(dir,
      "case,push.start,seed,impulse_recovered\n0,1.0,1,4\n1,1.0,2,8\n2,1.5,1,10\n3,1.5,2,10\n");
  const engine::FigureRender r = versusPlot(t, "push.start", SweepPlotDef{});
  const engine::PlotArea& a = r.panels.at(0);
  EXPECT_TRUE(colorNear(r.image, a.pixelX(1.0), a.pixelY(6.0), kFirst));  // mean of 4 and 8
  EXPECT_TRUE(colorNear(r.image, a.pixelX(1.25), a.pixelY(8.0), kFirst));
  EXPECT_FALSE(colorNear(r.image, a.pixelX(1.0), a.pixelY(8.0), kFirst));
}

TEST(SweepPlots, AHeatmapHasACellPerPairOfValues) {
  const TempDir dir;
  const ResultsTable t = table(dir,
      "case,R,Q,impulse_recovered\n0,0.01,1,1\n1,0.01,10,2\n2,0.1,1,3\n3,0.1,10,4\n4,1,1,5\n5,1,10,6\n");
  const engine::HeatmapRender h = heatmapPlot(t, "R", "Q", SweepPlotDef{});
  EXPECT_EQ(h.value_min, 1.0);
  EXPECT_EQ(h.value_max, 6.0);
  // the largest value, R = 1 (third column) and Q = 10 (second row), has the map's top colour
  const engine::Rgb top = engine::colorMapRgb(engine::ColorMap::Sequential, 1.0);
  EXPECT_EQ(h.image.pixel(h.left + 2 * h.cell_width + h.cell_width / 2, h.top + h.cell_height + h.cell_height / 2), top);
  // a pair without a row is named
  const ResultsTable gap = table(dir, "case,R,Q,impulse_recovered\n0,0.01,1,1\n1,0.1,10,2\n");
  EXPECT_THROW(heatmapPlot(gap, "R", "Q", SweepPlotDef{}), std::invalid_argument);
}

TEST(SweepPlots, BadColumnsAndDirectionsAreNamed) {
  const TempDir dir;
  const ResultsTable t = table(dir, "case,push.direction,impulse_recovered\n0,up,3\n");
  try {
    captureRegionPlot(t, "push.direction", SweepPlotDef{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("results.csv:2: 'up' is no direction"), std::string::npos) << e.what();
  }
  EXPECT_THROW(versusPlot(t, "push.start", SweepPlotDef{}), std::invalid_argument);
  const ResultsTable empty = table(dir, "case,push.start,impulse_recovered\n0,1,\n");
  EXPECT_THROW(versusPlot(empty, "push.start", SweepPlotDef{}), std::invalid_argument);
  EXPECT_THROW(table(dir, "case,a\n0,1,2\n"), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::app
