#include "control/actuator/sine_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace pushsim::control {
namespace {

TEST(SineFit, RecoversAmplitudePhaseAndOffsetExactly) {
  const double f = 3.7, dt = 1e-3, t0 = 0.42;
  std::vector<double> x;
  for (int k = 0; k < 1234; ++k) {  // not a whole number of periods on purpose
    const double t = t0 + k * dt;
    x.push_back(1.5 + 2.25 * std::sin(2 * std::numbers::pi * f * t - 0.8));
  }
  const SineFit fit = fitSine(x, t0, dt, f);
  EXPECT_NEAR(fit.amplitude, 2.25, 1e-12);
  EXPECT_NEAR(fit.phase, -0.8, 1e-12);
  EXPECT_NEAR(fit.offset, 1.5, 1e-12);
  EXPECT_NEAR(fit.rms_residual, 0.0, 1e-12);
  EXPECT_NEAR(std::arg(fit.phasor()), -0.8, 1e-12);
}

TEST(SineFit, IgnoresAnOrthogonalHarmonicOverWholePeriods) {
  const double f = 2.0, dt = 1e-3;
  std::vector<double> x;
  for (int k = 0; k < 2000; ++k) {  // 4 whole periods
    const double t = k * dt;
    x.push_back(std::cos(2 * std::numbers::pi * f * t) + 0.3 * std::sin(2 * std::numbers::pi * 3 * f * t));
  }
  const SineFit fit = fitSine(x, 0.0, dt, f);
  EXPECT_NEAR(fit.amplitude, 1.0, 1e-9);
  EXPECT_NEAR(fit.phase, std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(fit.rms_residual, 0.3 / std::sqrt(2.0), 1e-9);
}

TEST(SineFit, RejectsBadInput) {
  const std::vector<double> two{1.0, 2.0};
  EXPECT_THROW(fitSine(two, 0.0, 1e-3, 1.0), std::invalid_argument);
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(fitSine(x, 0.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(fitSine(x, 0.0, 1e-3, -1.0), std::invalid_argument);
  // 100 samples of 1 ms cover 1e-4 of a 1 mHz period: sine and constant are not separable
  EXPECT_THROW(fitSine(x, 0.0, 1e-3, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
