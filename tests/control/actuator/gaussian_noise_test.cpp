#include "control/actuator/gaussian_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pushsim::control {
namespace {

TEST(GaussianNoise, SameSeedSameSequenceDifferentSeedDifferent) {
  GaussianNoise a(42), b(42), c(43);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    const double x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
  a.reseed(42);
  GaussianNoise d(42);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(a.next(), d.next());
}

TEST(GaussianNoise, MomentsOfAStandardNormal) {
  GaussianNoise g(7);
  const int n = 200000;
  double sum = 0.0, sq = 0.0, quart = 0.0;
  int within_one = 0;
  for (int k = 0; k < n; ++k) {
    const double x = g.next();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sq += x * x;
    quart += x * x * x * x;
    within_one += std::abs(x) < 1.0;
  }
  // tolerances are 5 standard errors of each estimator
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sq / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(quart / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  // P(|x| < 1) = erf(1 / sqrt 2)
  const double p = std::erf(1.0 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(within_one) / n, p, 5.0 * std::sqrt(p * (1 - p) / n));
}

}  // namespace
}  // namespace pushsim::control
