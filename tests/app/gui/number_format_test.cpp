#include "app/gui/number_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pushsim::app {
namespace {

TEST(NumberFormat, SignificantDigitsWithoutTrailingZeros) {
  EXPECT_EQ(formatNumber(0.45), "0.45");
  EXPECT_EQ(formatNumber(0.450000001), "0.45");
  EXPECT_EQ(formatNumber(2.0), "2");
  EXPECT_EQ(formatNumber(-0.00012345), "-0.000123");
  EXPECT_EQ(formatNumber(1234.4), "1234");  // the integer part is not rounded away
  EXPECT_EQ(formatNumber(0.0012345), "0.00123");
  EXPECT_EQ(formatNumber(1.5e-7), "1.5e-07");
  EXPECT_EQ(formatNumber(2.5e7), "2.5e+07");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.3");
  EXPECT_EQ(formatNumber(-1e-12 * 0.0), "0");  // -0
  EXPECT_EQ(formatNumber(-0.0004999, 1), "-0.0005");
  EXPECT_EQ(formatNumber(3.14159265, 5), "3.1416");
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberFormat, QuantitiesSayWhenThereIsNoValue) {
  EXPECT_EQ(formatQuantity(0.45, "m"), "0.45 m");
  EXPECT_EQ(formatQuantity(12.0, ""), "12");
  EXPECT_EQ(formatQuantity(std::nan(""), "m", "no contact"), "no contact");
  EXPECT_EQ(formatQuantity(std::numeric_limits<double>::infinity(), "N"), "--");
  EXPECT_EQ(formatQuantity(-3.26, "N m", "--", 2), "-3.3 N m");
}

}  // namespace
}  // namespace pushsim::app
