#pragma once
// Shared fixtures of the walking-plan tests: our humanoid's stand soles and pose comparison.
#include <gtest/gtest.h>

#include <array>

#include "control/walking/sole_pose.hpp"

namespace pushsim::control::testing {

/// The soles of the humanoid's stand posture (docs/humanoid.md): (0, +-0.10), heading +x.
inline std::array<SolePose2, 2> standStart() {
  return {SolePose2{Eigen::Vector2d(0.0, 0.1), 0.0}, SolePose2{Eigen::Vector2d(0.0, -0.1), 0.0}};
}

inline void expectPoseNear(const SolePose2& actual, const SolePose2& expected, double tol) {
  EXPECT_NEAR(actual.p_W.x(), expected.p_W.x(), tol);
  EXPECT_NEAR(actual.p_W.y(), expected.p_W.y(), tol);
  EXPECT_NEAR(wrapAngle(actual.yaw - expected.yaw), 0.0, tol);
}

}  // namespace pushsim::control::testing
