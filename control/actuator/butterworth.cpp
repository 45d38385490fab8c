#include "control/actuator/butterworth.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pushsim::control {

BiquadCoeffs designButterworthLowpass2(double cutoff_hz, double sample_rate_hz) {
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0) {
    throw std::invalid_argument("Butterworth filter: sample rate must be finite and > 0 Hz, got " +
                                std::to_string(sample_rate_hz));
  }
  if (!std::isfinite(cutoff_hz) || cutoff_hz <= 0.0 || cutoff_hz >= 0.5 * sample_rate_hz) {
    throw std::invalid_argument("Butterworth filter: cutoff must lie in (0, " +
                                std::to_string(0.5 * sample_rate_hz) + ") Hz (below Nyquist), got " +
                                std::to_string(cutoff_hz));
  }
  // pre-warping: the bilinear map sends analog frequency 2 fs tan(w/2) to digital w
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k;
  const double d = 1.0 + std::numbers::sqrt2 * k + k2;
  BiquadCoeffs c;
  c.b0 = k2 / d;
  c.b1 = 2.0 * c.b0;
  c.b2 = c.b0;
  c.a1 = 2.0 * (k2 - 1.0) / d;
  c.a2 = (1.0 - std::numbers::sqrt2 * k + k2) / d;
  return c;
}

std::complex<double> biquadResponse(const BiquadCoeffs& c, double omega) {
  const std::complex<double> zi = std::polar(1.0, -omega);  // z^-1
  const std::complex<double> zi2 = zi * zi;
  return (c.b0 + c.b1 * zi + c.b2 * zi2) / (1.0 + c.a1 * zi + c.a2 * zi2);
}

BiquadBank makeBiquadBank(const BiquadCoeffs& coeffs, int n) {
  if (n < 0) throw std::invalid_argument("BiquadBank: channel count must be >= 0");
  return BiquadBank{coeffs, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
}

void resetBiquadBank(BiquadBank& bank, const Eigen::Ref<const Eigen::VectorXd>& x0) {
  const BiquadCoeffs& c = bank.coeffs;
  // with x = y = x0 constant: s2 = (b2 - a2) x0, s1 = (b1 - a1) x0 + s2
  bank.s2 = (c.b2 - c.a2) * x0;
  bank.s1 = (c.b1 - c.a1) * x0 + bank.s2;
}

void filterBiquadBank(BiquadBank& bank, const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> y) {
  const BiquadCoeffs& c = bank.coeffs;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    const double yi = c.b0 * xi + bank.s1[i];
    bank.s1[i] = c.b1 * xi - c.a1 * yi + bank.s2[i];
    bank.s2[i] = c.b2 * xi - c.a2 * yi;
    y[i] = yi;
  }
}

}  // namespace pushsim::control
