#pragma once
// SplitMix64 (Steele, Lea and Flood 2014, "Fast splittable pseudorandom number generators"): a
// fixed, portable stream of 64-bit draws. The project's random draws that must replay on every
// machine (the hand benchmark's pools, a sweep's samples, a scenario's random pushes) come from
// it, not from <random>'s distributions, whose algorithms the C++ standard leaves to each library.
#include <cstdint>

namespace pushsim::control {

/// Advances `state` by the golden gamma and returns the mixed draw.
inline std::uint64_t splitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// The top 53 bits of a draw as a double in [0, 1).
inline double unitInterval(std::uint64_t draw) { return static_cast<double>(draw >> 11) * 0x1.0p-53; }

}  // namespace pushsim::control
