#pragma once
// Second-order Butterworth low-pass, designed by the bilinear transform with pre-warping,
// and a bank of such filters run side by side (one per joint). The robot filtered its
// potentiometer positions and differentiated velocities with this filter at 25 Hz, 5 % of
// the 500 Hz Nyquist frequency (thesis sec. 2.1).
#include <complex>

#include <Eigen/Core>

namespace pushsim::control {

/// Coefficients of the biquad H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2).
struct BiquadCoeffs {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0;
  double a1 = 0.0, a2 = 0.0;
};

/// Designs the 2nd-order Butterworth low-pass with cutoff `cutoff_hz` [Hz] for samples at
/// `sample_rate_hz` [Hz]. The analog prototype 1/(s^2 + sqrt(2) s + 1) is scaled to the
/// pre-warped cutoff 2 fs tan(pi fc / fs) before the bilinear map s = 2 fs (z-1)/(z+1), so the
/// digital filter is exactly -3 dB at fc and has unit DC gain. With K = tan(pi fc / fs):
///   b0 = K^2 / D, b1 = 2 b0, b2 = b0, a1 = 2 (K^2 - 1) / D, a2 = (1 - sqrt(2) K + K^2) / D,
///   D = 1 + sqrt(2) K + K^2.
/// @throws std::invalid_argument unless 0 < cutoff_hz < sample_rate_hz / 2 (both finite).
BiquadCoeffs designButterworthLowpass2(double cutoff_hz, double sample_rate_hz);

/// Frequency response H(e^{j w}) of the biquad at normalised frequency `omega` [rad/sample]
/// (omega = 2 pi f / fs).
std::complex<double> biquadResponse(const BiquadCoeffs& c, double omega);

/// n independent biquads with the same coefficients (transposed direct form II), one per
/// joint. Plain data: the state is two numbers per channel.
struct BiquadBank {
  BiquadCoeffs coeffs;
  Eigen::VectorXd s1;  // first delay state per channel [unit of the signal]
  Eigen::VectorXd s2;  // second delay state per channel [unit of the signal]
};

/// A bank of `n` channels with zero state. @throws std::invalid_argument if n < 0.
BiquadBank makeBiquadBank(const BiquadCoeffs& coeffs, int n);

/// Sets every channel to the steady state of a constant input `x0` (the output then starts
/// at x0 instead of rising from zero, which matters for joint positions far from zero).
/// @pre x0.size() == bank.s1.size()
void resetBiquadBank(BiquadBank& bank, const Eigen::Ref<const Eigen::VectorXd>& x0);

/// Filters one sample per channel: y = H(x). Allocation-free. `x` and `y` may alias.
/// @pre x.size() == y.size() == bank.s1.size()
void filterBiquadBank(BiquadBank& bank, const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> y);

}  // namespace pushsim::control
