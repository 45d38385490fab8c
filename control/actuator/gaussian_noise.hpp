#pragma once
// Reproducible Gaussian noise. std::mt19937_64 produces the same bits on every standard
// library, but std::normal_distribution does not (its algorithm is unspecified), so the
// normal deviates are made here by the Box-Muller transform: a seed gives the same noise
// on every platform, and a scenario's log stays byte-identical.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace pushsim::control {

/// Standard normal deviates from a seeded 64-bit Mersenne twister.
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed = 0) : engine_(seed) {}

  /// Restarts the sequence from `seed`.
  void reseed(std::uint64_t seed) {
    engine_.seed(seed);
    has_spare_ = false;
  }

  /// One N(0, 1) sample.
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1] so that log(u1) is finite; u2 in [0, 1)
    const double u1 = 1.0 - uniform53();
    const double u2 = uniform53();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  // uniform on [0, 1) from the top 53 bits (one double mantissa)
  double uniform53() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace pushsim::control
