#pragma once
// Least-squares fit of a sinusoid of known frequency, used to measure the amplitude ratio
// and phase lag of the torque tracking experiment (thesis Fig. 2.2).
#include <complex>
#include <span>

namespace pushsim::control {

/// x(t) ~= offset + amplitude sin(2 pi f t + phase).
struct SineFit {
  double amplitude = 0.0;  // [unit of the samples], >= 0
  double phase = 0.0;      // [rad], in (-pi, pi]
  double offset = 0.0;     // [unit of the samples]
  double rms_residual = 0.0;  // RMS of the samples minus the fitted sine [unit of the samples]

  /// The phasor amplitude * exp(j phase): the ratio of two fits' phasors is the complex
  /// gain between the two signals.
  std::complex<double> phasor() const;
};

/// Fits samples x[k] taken at t_k = t0 + k dt to a sine of frequency `freq_hz` [Hz]
/// (3-parameter least squares: sine, cosine and constant terms).
/// @throws std::invalid_argument if there are fewer than 3 samples, dt or freq_hz is not
/// > 0, or the samples span so little of a period that the fit is singular.
SineFit fitSine(std::span<const double> x, double t0, double dt, double freq_hz);

}  // namespace pushsim::control
