#include "control/model/so3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace pushsim::control {
namespace {

Eigen::Vector3d randomAxis(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

TEST(So3, SkewIsTheCrossProduct) {
  const Eigen::Vector3d w(0.3, -1.2, 2.0);
  const Eigen::Vector3d u(-0.7, 0.1, 0.4);
  EXPECT_LT((skew(w) * u - w.cross(u)).norm(), 1e-15);
  EXPECT_LT((skew(w) + skew(w).transpose()).norm(), 1e-15);
}

TEST(So3, ExpMatchesEigenAngleAxis) {
  std::mt19937 rng(1);
  for (double angle : {1e-9, 1e-5, 0.3, 1.0, 2.5, 3.1}) {
    const Eigen::Vector3d a = randomAxis(rng);
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, a).toRotationMatrix();
    EXPECT_LT((expSO3(a * angle) - expected).norm(), 1e-14) << angle;
    EXPECT_LT((axisAngleRotation(a, angle) - expected).norm(), 1e-14) << angle;
    EXPECT_LT((quatExp(a * angle).toRotationMatrix() - expected).norm(), 1e-14) << angle;
  }
}

TEST(So3, LogInvertsExpUpToPi) {
  std::mt19937 rng(2);
  for (double angle : {0.0, 1e-12, 1e-7, 1e-3, 0.5, 2.0, 3.0, M_PI - 1e-7}) {
    const Eigen::Vector3d w = randomAxis(rng) * angle;
    EXPECT_LT((logSO3(expSO3(w)) - w).norm(), 1e-9 * (1.0 + angle)) << angle;
    EXPECT_LT((quatLog(quatExp(w)) - w).norm(), 1e-12 * (1.0 + angle)) << angle;
    // -q is the same rotation
    Eigen::Quaterniond minus = quatExp(w);
    minus.coeffs() *= -1.0;
    EXPECT_LT((quatLog(minus) - w).norm(), 1e-12 * (1.0 + angle)) << angle;
  }
}

TEST(So3, LogOfRotationBeyondPiWrapsToShortestRotation) {
  const Eigen::Vector3d a(0.0, 0.0, 1.0);
  const Eigen::Vector3d w = quatLog(quatExp(a * (M_PI + 0.5)));
  EXPECT_NEAR(w.norm(), M_PI - 0.5, 1e-12);
  EXPECT_NEAR(w.z(), -(M_PI - 0.5), 1e-12);
}

TEST(So3, ExpIsFirstOrderTheSkew) {
  const Eigen::Vector3d w(0.2, -0.1, 0.3);
  const double eps = 1e-7;
  const Eigen::Matrix3d derivative = (expSO3(w * eps) - expSO3(-w * eps)) / (2.0 * eps);
  EXPECT_LT((derivative - skew(w)).norm(), 1e-8);
}

}  // namespace
}  // namespace pushsim::control
