#include "control/hand/mccormick.hpp"

#include <gtest/gtest.h>

#include <random>

namespace pushsim::control {
namespace {

TEST(McCormick, EnvelopeContainsTheProductEverywhereInTheBox) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    McCormickBox b;
    b.s_lo = -0.05 * U(rng);
    b.s_hi = 0.05 * U(rng);
    b.f_lo = -300.0 * U(rng);
    b.f_hi = 300.0 * U(rng);
    const double s = b.s_lo + (b.s_hi - b.s_lo) * U(rng);
    const double f = b.f_lo + (b.f_hi - b.f_lo) * U(rng);
    const WRange r = mcCormickRange(b, s, f);
    EXPECT_LE(r.lo, s * f + 1e-12);
    EXPECT_GE(r.hi, s * f - 1e-12);
  }
}

TEST(McCormick, ExactOnTheEdgesLoosestInTheCentre) {
  const McCormickBox b{-0.02, 0.02, -100.0, 250.0};
  for (double f : {-100.0, 0.0, 17.0, 250.0}) {
    for (double s : {b.s_lo, b.s_hi}) {
      const WRange r = mcCormickRange(b, s, f);
      EXPECT_NEAR(r.lo, s * f, 1e-12);
      EXPECT_NEAR(r.hi, s * f, 1e-12);
    }
  }
  for (double s : {-0.02, -0.005, 0.0, 0.013, 0.02}) {
    for (double f : {b.f_lo, b.f_hi}) {
      const WRange r = mcCormickRange(b, s, f);
      EXPECT_NEAR(r.lo, s * f, 1e-12);
      EXPECT_NEAR(r.hi, s * f, 1e-12);
    }
  }
  // at the centre the width is (s_hi - s_lo)(f_hi - f_lo) / 2
  const WRange c = mcCormickRange(b, 0.0, 75.0);
  EXPECT_NEAR(c.hi - c.lo, 0.04 * 350.0 / 2.0, 1e-12);
}

}  // namespace
}  // namespace pushsim::control
