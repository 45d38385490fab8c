#include "app/gui/plot_history.hpp"

#include <gtest/gtest.h>

namespace pushsim::app {
namespace {

TEST(PlotHistory, KeepsTheNewestSamplesInOrder) {
  PlotHistory h({"a", "b"}, 4);
  EXPECT_EQ(h.channel("b"), 1);
  EXPECT_EQ(h.channel("c"), -1);
  for (int i = 0; i < 7; ++i) {
    const float v[2] = {static_cast<float>(i), static_cast<float>(10 * i)};
    h.append(0.1 * i, v);
  }
  EXPECT_EQ(h.size(), 4u);
  PlotSeries s;
  h.copy({1, 0}, 100.0, s);
  ASSERT_EQ(s.t.size(), 4u);
  ASSERT_EQ(s.values.size(), 2u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_FLOAT_EQ(s.t[k], static_cast<float>(0.1 * (3 + k)));
    EXPECT_FLOAT_EQ(s.values[0][k], 10.0f * (3 + k));
    EXPECT_FLOAT_EQ(s.values[1][k], static_cast<float>(3 + k));
  }
  // the window keeps what is at most 0.15 s older than the newest sample
  h.copy({0}, 0.15, s);
  ASSERT_EQ(s.t.size(), 2u);
  EXPECT_FLOAT_EQ(s.values[0][0], 5.0f);
  EXPECT_THROW(h.copy({2}, 1.0, s), std::out_of_range);
  h.clear();
  h.copy({0}, 1.0, s);
  EXPECT_TRUE(s.t.empty());
  EXPECT_THROW(PlotHistory({"a"}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::app
