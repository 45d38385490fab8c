#include "engine/render/edge_aa.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushsim::engine {
namespace {

// an RGBA frame stored bottom-up, as glReadPixels returns it, from a top-down painter
template <typename Paint>
std::vector<std::uint8_t> bottomUp(int w, int h, Paint paint, std::uint8_t tag = 255) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(h - 1 - y) * w + x) * 4;
      const std::uint8_t v = paint(x, y);
      p[0] = v;
      p[1] = v;
      p[2] = v;
      p[3] = tag;
    }
  }
  return rgba;
}

TEST(EdgeAa, WithoutFilteringTheFrameIsFlippedAndAlphaDropped) {
  const auto rgba = bottomUp(5, 4, [](int x, int y) { return static_cast<std::uint8_t>(10 * y + x); });
  ImageRgb8 out;
  std::vector<std::uint8_t> luma;
  resolveFrame(rgba.data(), 5, 4, false, {}, out, luma);
  ASSERT_EQ(out.width, 5);
  ASSERT_EQ(out.height, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 5; ++x) EXPECT_EQ(out.at(x, y)[0], 10 * y + x);
  }
}

TEST(EdgeAa, ConversionKeepsEveryChannelOfEveryPixelWhateverTheWidth) {
  // the RGB copy stores 4 bytes per pixel and lets the next pixel overwrite the 4th: the
  // last pixel of each row, and rows of one pixel, must still come out whole
  for (int w : {1, 2, 3, 7}) {
    const int h = 3;
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(11 + 7 * i);
    ImageRgb8 out;
    std::vector<std::uint8_t> luma;
    resolveFrame(rgba.data(), w, h, false, {}, out, luma);
    ASSERT_EQ(out.rgb.size(), static_cast<std::size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* src = rgba.data() + (static_cast<std::size_t>(h - 1 - y) * w + x) * 4;
        for (int k = 0; k < 3; ++k) EXPECT_EQ(out.at(x, y)[k], src[k]) << w << ": " << x << "," << y << "," << k;
      }
    }
  }
}

TEST(EdgeAa, FlatAreasAndStraightEdgesStayExact) {
  // a vertical edge on pixel boundaries has no stair steps: nothing to smooth
  const auto rgba = bottomUp(40, 30, [](int x, int) { return x < 20 ? 30 : 220; });
  ImageRgb8 out;
  std::vector<std::uint8_t> luma;
  resolveFrame(rgba.data(), 40, 30, true, {}, out, luma);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) EXPECT_EQ(out.at(x, y)[0], x < 20 ? 30 : 220) << x << "," << y;
  }
}

TEST(EdgeAa, StairStepsOfASlantedEdgeGetIntermediateValues) {
  // a hard edge of slope 1/8: steps of 8 pixels
  const int w = 80, h = 40;
  auto inside = [](int x, int y) { return 8 * (y - 10) > x; };
  const auto rgba = bottomUp(w, h, [&](int x, int y) { return inside(x, y) ? 230 : 20; });
  ImageRgb8 out;
  std::vector<std::uint8_t> luma;
  resolveFrame(rgba.data(), w, h, true, {}, out, luma);
  int intermediate = 0;
  double error_hard = 0.0;
  double error_filtered = 0.0;
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      const int v = out.at(x, y)[0];
      if (v > 25 && v < 225) ++intermediate;
      // the exact coverage of the pixel by the half plane 8 (y' - 10) > x', by supersampling
      int covered = 0;
      for (int sy = 0; sy < 8; ++sy) {
        for (int sx = 0; sx < 8; ++sx) covered += 8.0 * (y + (sy + 0.5) / 8.0 - 0.5 - 10.0) > x + (sx + 0.5) / 8.0 - 0.5;
      }
      const double ideal = 20.0 + 210.0 * covered / 64.0;
      error_hard += std::abs((inside(x, y) ? 230 : 20) - ideal);
      error_filtered += std::abs(v - ideal);
    }
  }
  EXPECT_GT(intermediate, 40);
  // closer to the true coverage than the aliased frame
  EXPECT_LT(error_filtered, 0.7 * error_hard) << error_filtered << " vs " << error_hard;
}

TEST(EdgeAa, KeepSharpRectanglesAreCopied) {
  const int w = 40, h = 40;
  const auto rgba = bottomUp(w, h, [](int x, int y) { return 4 * (y - 10) > x ? 230 : 20; });
  ImageRgb8 filtered;
  ImageRgb8 sharp;
  std::vector<std::uint8_t> luma;
  resolveFrame(rgba.data(), w, h, true, {}, filtered, luma);
  resolveFrame(rgba.data(), w, h, true, {PixelRect{0, 0, w, h}}, sharp, luma);
  ImageRgb8 plain;
  resolveFrame(rgba.data(), w, h, false, {}, plain, luma);
  EXPECT_NE(filtered.rgb, plain.rgb);
  EXPECT_EQ(sharp.rgb, plain.rgb);
}

TEST(EdgeAa, PatternsInsideOneTaggedSurfaceAreLeftToItsShader) {
  const int w = 80, h = 40;
  auto paint = [](int x, int y) -> std::uint8_t { return 8 * (y - 10) > x ? 230 : 20; };
  ImageRgb8 solid;
  ImageRgb8 surface;
  ImageRgb8 plain;
  std::vector<std::uint8_t> luma;
  const auto as_solid = bottomUp(w, h, paint);
  const auto as_surface = bottomUp(w, h, paint, 64);
  resolveFrame(as_solid.data(), w, h, true, {}, solid, luma);
  resolveFrame(as_surface.data(), w, h, true, {}, surface, luma);
  resolveFrame(as_solid.data(), w, h, false, {}, plain, luma);
  EXPECT_NE(solid.rgb, plain.rgb);
  EXPECT_EQ(surface.rgb, plain.rgb);
  // where two tagged surfaces meet, the edge is geometry and gets filtered
  auto two_surfaces = bottomUp(w, h, paint, 64);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (8 * (y - 10) > x) two_surfaces[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4 + 3] = 128;
    }
  }
  ImageRgb8 met;
  resolveFrame(two_surfaces.data(), w, h, true, {}, met, luma);
  EXPECT_EQ(met.rgb, solid.rgb);
}

TEST(EdgeAa, SameInputSameOutputWhateverTheThreads) {
  const auto rgba = bottomUp(64, 96, [](int x, int y) { return (x * x + 3 * y * y) % 97 < 40 ? 200 : 40; });
  ImageRgb8 a;
  ImageRgb8 b;
  std::vector<std::uint8_t> luma;
  resolveFrame(rgba.data(), 64, 96, true, {}, a, luma);
  resolveFrame(rgba.data(), 64, 96, true, {}, b, luma);
  EXPECT_EQ(a.rgb, b.rgb);
  for (int threads : {2, 3, 5}) {
    ImageRgb8 c;
    resolveFrame(rgba.data(), 64, 96, true, {}, c, luma, threads);
    EXPECT_EQ(a.rgb, c.rgb) << threads << " threads";
  }
}

}  // namespace
}  // namespace pushsim::engine
