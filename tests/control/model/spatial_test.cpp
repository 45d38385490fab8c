#include "control/model/spatial.hpp"

#include <gtest/gtest.h>

#include "control/model/so3.hpp"

namespace pushsim::control {
namespace {

// motion cross product as a matrix: (a x) = [[W, V], [0, W]]
Matrix6d crossMotionMatrix(const Vector6d& a) {
  Matrix6d X = Matrix6d::Zero();
  X.topLeftCorner<3, 3>() = skew(a.tail<3>());
  X.bottomRightCorner<3, 3>() = skew(a.tail<3>());
  X.topRightCorner<3, 3>() = skew(a.head<3>());
  return X;
}

TEST(Spatial, ForceCrossIsMinusTransposedMotionCross) {
  Vector6d a;
  a << 0.3, -1.0, 0.2, 0.7, 0.1, -0.5;
  Vector6d f;
  f << -0.2, 0.4, 1.1, 0.3, -0.6, 0.9;
  const Matrix6d X = crossMotionMatrix(a);
  EXPECT_LT((spatial::crossMotion(a, f) - X * f).norm(), 1e-15);
  EXPECT_LT((spatial::crossForce(a, f) + X.transpose() * f).norm(), 1e-15);
  // power is invariant: (a x m) . f + m . (a x* f) = 0
  EXPECT_NEAR(spatial::crossMotion(a, f).dot(a) + f.dot(spatial::crossForce(a, a)), 0.0, 1e-15);
}

TEST(Spatial, InertiaTimesTwistIsTheMomentumOfAPointMassCloud) {
  // two point masses: momentum (sum m v_i; sum r_i x m v_i) about the origin
  const double m1 = 2.0, m2 = 0.5;
  const Eigen::Vector3d r1(0.3, -0.1, 0.2), r2(-0.4, 0.5, 0.1);
  spatial::Inertia I;
  for (const auto& [m, r] : {std::pair{m1, r1}, std::pair{m2, r2}}) {
    spatial::Inertia point;
    point.m = m;
    point.h = m * r;
    point.I = m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    I += point;
  }
  Vector6d V;
  V << 0.2, 0.3, -0.1, 1.0, -0.5, 0.4;
  Vector6d expected = Vector6d::Zero();
  for (const auto& [m, r] : {std::pair{m1, r1}, std::pair{m2, r2}}) {
    const Eigen::Vector3d vel = V.head<3>() + V.tail<3>().cross(r);
    expected.head<3>() += m * vel;
    expected.tail<3>() += r.cross(m * vel);
  }
  EXPECT_LT((I * V - expected).norm(), 1e-15);
  EXPECT_LT((I.matrix() * V - expected).norm(), 1e-15);
  EXPECT_LT((I.matrix() - I.matrix().transpose()).norm(), 1e-15);
}

}  // namespace
}  // namespace pushsim::control
