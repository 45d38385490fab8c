#include "app/gui/window_fit.hpp"

#include <gtest/gtest.h>

namespace pushsim::app {
namespace {

// the defect: 720 px of client area, plus a title bar, on a screen 800 px high with a task bar
TEST(WindowFit, TheDefaultSizeFitsASmallScreensWorkAreaWithAMargin) {
  const ScreenRect area{0, 0, 1280, 770};  // 1280 x 800 less a 30 px task bar
  const WindowFitDef def;
  const ScreenRect w = fitWindow(0, 0, area, def);
  EXPECT_EQ(w.width, 1280 - 2 * def.margin);
  EXPECT_EQ(w.height, 770 - def.decoration - 2 * def.margin);
  // inside the work area, title bar included, and centred
  EXPECT_GE(w.x, area.x);
  EXPECT_LE(w.x + w.width, area.x + area.width);
  EXPECT_GE(w.y - def.decoration, area.y);
  EXPECT_LE(w.y + w.height, area.y + area.height);
  EXPECT_EQ(w.x, def.margin);
  EXPECT_EQ(w.y, def.decoration + def.margin);
}

TEST(WindowFit, ABigScreenKeepsTheDefaultSizeCentred) {
  const ScreenRect area{1920, 0, 1920, 1040};  // the second monitor, right of the first
  const ScreenRect w = fitWindow(0, 0, area);
  EXPECT_EQ(w.width, 1280);
  EXPECT_EQ(w.height, 720);
  EXPECT_EQ(w.x, 1920 + (1920 - 1280) / 2);
  const WindowFitDef def;
  EXPECT_EQ(w.y, def.decoration + (1040 - 720 - def.decoration) / 2);
}

TEST(WindowFit, ExplicitSizesAreKeptUnlessLargerThanTheWorkArea) {
  // Xvfb: a 1280 x 720 screen without a window manager, and the smoke test's explicit size
  const ScreenRect xvfb{0, 0, 1280, 720};
  const ScreenRect w = fitWindow(1280, 720, xvfb);
  EXPECT_EQ(w.width, 1280);
  EXPECT_EQ(w.height, 720);
  EXPECT_EQ(w.x, 0);
  EXPECT_EQ(w.y, 0);
  const ScreenRect big = fitWindow(2560, 1440, ScreenRect{0, 0, 1366, 738});
  EXPECT_EQ(big.width, 1366);
  EXPECT_EQ(big.height, 738);
  // one explicit, one default
  const ScreenRect mixed = fitWindow(800, 0, ScreenRect{0, 0, 1366, 738});
  EXPECT_EQ(mixed.width, 800);
  EXPECT_EQ(mixed.height, 738 - WindowFitDef{}.decoration - 2 * WindowFitDef{}.margin);
}

TEST(WindowFit, NoMonitorKeepsTheRequestAndTinyScreensTheMinimum) {
  const ScreenRect none = fitWindow(0, 0, std::nullopt);
  EXPECT_EQ(none.width, 1280);
  EXPECT_EQ(none.height, 720);
  EXPECT_EQ(fitWindow(1000, 600, std::nullopt).height, 600);
  const ScreenRect tiny = fitWindow(0, 0, ScreenRect{0, 0, 300, 200});
  EXPECT_EQ(tiny.width, WindowFitDef{}.min_width);
  EXPECT_EQ(tiny.height, WindowFitDef{}.min_height);
}

}  // namespace
}  // namespace pushsim::app
