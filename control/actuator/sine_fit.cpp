#include "control/actuator/sine_fit.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace pushsim::control {

std::complex<double> SineFit::phasor() const { return std::polar(amplitude, phase); }

SineFit fitSine(std::span<const double> x, double t0, double dt, double freq_hz) {
  if (x.size() < 3) {
    throw std::invalid_argument("fitSine: need at least 3 samples, got " +
                                std::to_string(x.size()));
  }
  if (!(dt > 0.0) || !(freq_hz > 0.0) || !std::isfinite(dt) || !std::isfinite(freq_hz) ||
      !std::isfinite(t0)) {
    throw std::invalid_argument("fitSine: t0 must be finite and dt, freq_hz > 0");
  }
  // normal equations of x ~= s sin(wt) + c cos(wt) + o
  const double w = 2.0 * std::numbers::pi * freq_hz;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    const Eigen::Vector3d row(std::sin(w * t), std::cos(w * t), 1.0);
    ata += row * row.transpose();
    atb += row * x[k];
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  const Eigen::Vector3d diag = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || diag.minCoeff() <= 1e-9 * diag.maxCoeff()) {
    throw std::invalid_argument("fitSine: samples do not determine a sine at " +
                                std::to_string(freq_hz) + " Hz (too short a window?)");
  }
  const Eigen::Vector3d p = ldlt.solve(atb);
  // s sin + c cos = A sin(wt + phi) with A cos(phi) = s, A sin(phi) = c
  SineFit fit;
  fit.amplitude = std::hypot(p[0], p[1]);
  fit.phase = std::atan2(p[1], p[0]);
  fit.offset = p[2];
  double sq = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    const double r = x[k] - (p[0] * std::sin(w * t) + p[1] * std::cos(w * t) + p[2]);
    sq += r * r;
  }
  fit.rms_residual = std::sqrt(sq / static_cast<double>(x.size()));
  return fit;
}

}  // namespace pushsim::control
