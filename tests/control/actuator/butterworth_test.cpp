#include "control/actuator/butterworth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "control/actuator/sine_fit.hpp"

namespace pushsim::control {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Independent closed form: the analog Butterworth poles wc exp(j(pi/2 + pi/4)), its
// conjugate, mapped by the bilinear transform z = (2fs + s)/(2fs - s), with the pre-warped
// wc = 2 fs tan(pi fc / fs); both zeros at z = -1; gain for unit DC gain.
BiquadCoeffs fromPoles(double fc, double fs) {
  const double wc = 2.0 * fs * std::tan(kPi * fc / fs);
  const cd s = wc * std::polar(1.0, 0.75 * kPi);
  const cd z = (2.0 * fs + s) / (2.0 * fs - s);
  BiquadCoeffs c;
  c.a1 = -2.0 * z.real();  // -(z + conj z)
  c.a2 = std::norm(z);     // z conj z
  const double k = (1.0 + c.a1 + c.a2) / 4.0;  // numerator k (1 + z^-1)^2 at z = 1 is 4k
  c.b0 = k;
  c.b1 = 2.0 * k;
  c.b2 = k;
  return c;
}

TEST(Butterworth, CoefficientsMatchBilinearMappedPoles) {
  for (const auto& [fc, fs] : std::vector<std::pair<double, double>>{
           {25.0, 1000.0}, {1.0, 1000.0}, {100.0, 1000.0}, {400.0, 1000.0}, {25.0, 5000.0}}) {
    const BiquadCoeffs c = designButterworthLowpass2(fc, fs);
    const BiquadCoeffs r = fromPoles(fc, fs);
    EXPECT_NEAR(c.b0, r.b0, 1e-14) << fc << " Hz at " << fs;
    EXPECT_NEAR(c.b1, r.b1, 1e-14);
    EXPECT_NEAR(c.b2, r.b2, 1e-14);
    EXPECT_NEAR(c.a1, r.a1, 1e-13);
    EXPECT_NEAR(c.a2, r.a2, 1e-13);
  }
}

TEST(Butterworth, DefaultDesignNumbers) {
  // 25 Hz at 1 kHz, K = tan(pi/40): values of the closed form in the header
  const double k = std::tan(kPi / 40.0);
  const double d = 1.0 + std::sqrt(2.0) * k + k * k;
  const BiquadCoeffs c = designButterworthLowpass2(25.0, 1000.0);
  EXPECT_DOUBLE_EQ(c.b0, k * k / d);
  EXPECT_DOUBLE_EQ(c.a1, 2.0 * (k * k - 1.0) / d);
  EXPECT_DOUBLE_EQ(c.a2, (1.0 - std::sqrt(2.0) * k + k * k) / d);
  // the poles lie inside the unit circle: a2 = |z|^2 < 1
  EXPECT_LT(c.a2, 1.0);
  EXPECT_GT(c.a2, 0.0);
}

TEST(Butterworth, UnitDcGainAndMinusThreeDecibelsAtCutoffAnalytically) {
  const BiquadCoeffs c = designButterworthLowpass2(25.0, 1000.0);
  EXPECT_NEAR(std::abs(biquadResponse(c, 0.0)), 1.0, 1e-14);
  EXPECT_NEAR((c.b0 + c.b1 + c.b2) / (1.0 + c.a1 + c.a2), 1.0, 1e-14);
  // pre-warping puts the half-power point exactly at fc; Butterworth |H|^2 = 1/(1 + (W/Wc)^4)
  EXPECT_NEAR(std::abs(biquadResponse(c, 2.0 * kPi * 25.0 / 1000.0)), std::sqrt(0.5), 1e-13);
  const double w = 2.0 * kPi * 60.0 / 1000.0;
  const double ratio = std::tan(w / 2.0) / std::tan(kPi * 25.0 / 1000.0);
  EXPECT_NEAR(std::abs(biquadResponse(c, w)), 1.0 / std::sqrt(1.0 + std::pow(ratio, 4)), 1e-13);
}

// amplitude ratio of the filter's steady-state output for a sine at f [Hz]
double measuredGain(const BiquadCoeffs& c, double fs, double f) {
  BiquadBank bank = makeBiquadBank(c, 1);
  Eigen::VectorXd x(1), y(1);
  const int settle = 2000, window = static_cast<int>(std::lround(20.0 * fs / f));
  std::vector<double> out;
  for (int k = 0; k < settle + window; ++k) {
    x[0] = std::sin(2.0 * kPi * f * k / fs);
    filterBiquadBank(bank, x, y);
    if (k >= settle) out.push_back(y[0]);
  }
  return fitSine(out, settle / fs, 1.0 / fs, f).amplitude;
}

TEST(Butterworth, MeasuredSineAmplitudeIsMinusThreeDecibelsAtCutoff) {
  const BiquadCoeffs c = designButterworthLowpass2(25.0, 1000.0);
  EXPECT_NEAR(measuredGain(c, 1000.0, 25.0), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(20.0 * std::log10(measuredGain(c, 1000.0, 25.0)), -3.0103, 1e-4);
  // well below cutoff: passes; well above: at least 12 dB/octave roll-off
  EXPECT_NEAR(measuredGain(c, 1000.0, 1.0), 1.0, 1e-5);
  EXPECT_LT(measuredGain(c, 1000.0, 100.0), 1.0 / 16.0 + 0.01);
}

TEST(Butterworth, StepResponseSettlesAtTheInputAndResetStartsInSteadyState) {
  BiquadBank bank = makeBiquadBank(designButterworthLowpass2(25.0, 1000.0), 2);
  Eigen::VectorXd x(2), y(2);
  x << 1.5, -0.25;
  for (int k = 0; k < 2000; ++k) filterBiquadBank(bank, x, y);
  EXPECT_NEAR(y[0], 1.5, 1e-12);
  EXPECT_NEAR(y[1], -0.25, 1e-12);

  BiquadBank fresh = makeBiquadBank(bank.coeffs, 2);
  resetBiquadBank(fresh, x);
  for (int k = 0; k < 5; ++k) {
    filterBiquadBank(fresh, x, y);
    EXPECT_NEAR(y[0], 1.5, 1e-14);
    EXPECT_NEAR(y[1], -0.25, 1e-14);
  }
}

TEST(Butterworth, RejectsCutoffsOutsideTheBand) {
  EXPECT_THROW(designButterworthLowpass2(0.0, 1000.0), std::invalid_argument);
  EXPECT_THROW(designButterworthLowpass2(500.0, 1000.0), std::invalid_argument);
  EXPECT_THROW(designButterworthLowpass2(25.0, -1.0), std::invalid_argument);
  EXPECT_THROW(designButterworthLowpass2(std::nan(""), 1000.0), std::invalid_argument);
  try {
    designButterworthLowpass2(600.0, 1000.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Nyquist"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::control
