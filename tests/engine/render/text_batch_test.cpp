#include "engine/render/text_batch.hpp"

#include <gtest/gtest.h>

namespace pushsim::engine {
namespace {

TEST(TextBatch, WidthScalesWithTheFontAndTheText) {
  const int w1 = TextBatch::textWidth("150 N", 1);
  EXPECT_GT(w1, 20);
  EXPECT_EQ(TextBatch::textWidth("150 N", 3), 3 * w1);
  EXPECT_GT(TextBatch::textWidth("150 N push", 1), w1);
  EXPECT_EQ(TextBatch::textWidth("", 2), 0);
}

TEST(TextBatch, GlyphQuadsStayInsideTheTextBox) {
  TextBatch batch;
  const int scale = 2;
  batch.addText(10.0f, 20.0f, "t = 1.25 s", Rgba{}, scale);
  ASSERT_GT(batch.quadCount(), 10u);
  ASSERT_EQ(batch.vertices().size(), 4 * batch.quadCount());
  const float right = 10.0f + static_cast<float>(TextBatch::textWidth("t = 1.25 s", scale));
  const float bottom = 20.0f + static_cast<float>(TextBatch::lineHeight(scale));
  // the drop shadow is offset by scale / 2 px
  for (const TextVertex& v : batch.vertices()) {
    EXPECT_GE(v.x, 10.0f);
    EXPECT_LE(v.x, right + 1.0f);
    EXPECT_GE(v.y, 20.0f);
    EXPECT_LE(v.y, bottom + 1.0f);
  }
  batch.clear();
  EXPECT_EQ(batch.quadCount(), 0u);
}

TEST(TextBatch, TextIsDrawnOverItsShadowInItsColour) {
  TextBatch batch;
  batch.addText(0.0f, 0.0f, "A", Rgba{1.0f, 0.5f, 0.0f, 1.0f}, 1);
  const std::vector<TextVertex>& v = batch.vertices();
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.front().rgba[0], 0);  // shadow first
  EXPECT_EQ(v.back().rgba[0], 255);
  EXPECT_EQ(v.back().rgba[1], 128);
  EXPECT_EQ(v.back().rgba[2], 0);
}

TEST(TextBatch, NonAsciiIsDrawnAsQuestionMarks) {
  TextBatch a;
  TextBatch b;
  a.addText(0.0f, 0.0f, "F \xc3\xa9\t", Rgba{}, 1);
  b.addText(0.0f, 0.0f, "F ???", Rgba{}, 1);
  ASSERT_EQ(a.vertices().size(), b.vertices().size());
  EXPECT_EQ(TextBatch::textWidth("\xc3\xa9", 1), TextBatch::textWidth("??", 1));
}

TEST(TextBatch, RectangleIsOneQuad) {
  TextBatch batch;
  batch.addRect(1.0f, 2.0f, 30.0f, 40.0f, Rgba{0, 0, 0, 0.5f});
  ASSERT_EQ(batch.quadCount(), 1u);
  EXPECT_EQ(batch.vertices()[2].x, 30.0f);
  EXPECT_EQ(batch.vertices()[2].y, 40.0f);
  EXPECT_EQ(batch.vertices()[0].rgba[3], 128);
}

TEST(TextBatch, AutoScaleGrowsWithTheFrame) {
  EXPECT_EQ(TextBatch::autoScale(240), 1);
  EXPECT_EQ(TextBatch::autoScale(720), 2);
  EXPECT_EQ(TextBatch::autoScale(1080), 3);
}

}  // namespace
}  // namespace pushsim::engine
