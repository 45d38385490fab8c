#include "control/model/configuration.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control/model/so3.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

using testing::loadCase;

class ConfigurationTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    tree_ = loadCase(GetParam());
  }
  testing::TreeCase tree_;
};

TEST_P(ConfigurationTest, NeutralIsIdentityAndZero) {
  const Model& model = tree_.model;
  const Eigen::VectorXd q = neutral(model);
  ASSERT_EQ(q.size(), model.nq);
  EXPECT_EQ(q.head<3>().norm(), 0.0);
  EXPECT_EQ(q[6], 1.0);
  EXPECT_EQ(q.segment<3>(3).norm(), 0.0);
  EXPECT_EQ(q.tail(model.nj).norm(), 0.0);
}

TEST_P(ConfigurationTest, DifferenceInvertsIntegrate) {
  const Model& model = tree_.model;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q0 = testing::randomConfiguration(model, rng, 5.0);
    Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
    // keep the rotation below pi, where log(exp(w)) = w
    v.segment<3>(3) = v.segment<3>(3).normalized() * 3.0 * (trial + 1) / 21.0;
    const Eigen::VectorXd q1 = integrate(model, q0, v, 1.0);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-15);
    EXPECT_LT((difference(model, q0, q1) - v).norm(), 1e-12) << trial;
    // the other way round: integrate(q0, q1 - q0) = q1, quaternion up to sign
    const Eigen::VectorXd q2 = testing::randomConfiguration(model, rng, 5.0);
    Eigen::VectorXd back = integrate(model, q0, difference(model, q0, q2), 1.0);
    if (back.segment<4>(3).dot(q2.segment<4>(3)) < 0.0) back.segment<4>(3) *= -1.0;
    EXPECT_LT((back - q2).norm(), 1e-12) << trial;
  }
}

TEST_P(ConfigurationTest, IntegrateFollowsTheBaseVelocityConvention) {
  // p_WB' = R_WB v_B and R_WB' = R_WB [w_B]x at dt -> 0
  const Model& model = tree_.model;
  std::mt19937 rng(4);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng);
  const double dt = 1e-6;
  const Eigen::VectorXd qp = integrate(model, q, v, dt);
  const Eigen::VectorXd qm = integrate(model, q, v, -dt);
  const Eigen::Matrix3d R = baseQuaternion(q).toRotationMatrix();
  EXPECT_LT(((qp.head<3>() - qm.head<3>()) / (2 * dt) - R * v.head<3>()).norm(), 1e-8);
  const Eigen::Matrix3d Rdot =
      (baseQuaternion(qp).toRotationMatrix() - baseQuaternion(qm).toRotationMatrix()) / (2 * dt);
  EXPECT_LT((Rdot - R * skew(v.segment<3>(3))).norm(), 1e-8);
}

TEST_P(ConfigurationTest, IntegrateInPlaceAliases) {
  const Model& model = tree_.model;
  std::mt19937 rng(5);
  Eigen::VectorXd q = testing::randomConfiguration(model, rng);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng);
  const Eigen::VectorXd expected = integrate(model, q, v, 0.3);
  integrate(model, q, v, 0.3, q);
  EXPECT_LT((q - expected).norm(), 1e-15);
}

TEST_P(ConfigurationTest, WrongSizesAndBadQuaternionsThrow) {
  const Model& model = tree_.model;
  const Eigen::VectorXd q = neutral(model);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  EXPECT_THROW(integrate(model, q, Eigen::VectorXd::Zero(model.nv + 1), 0.1), std::invalid_argument);
  EXPECT_THROW(difference(model, q, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  Eigen::VectorXd zero_quat = q;
  zero_quat.segment<4>(3).setZero();
  EXPECT_THROW(normalizeConfiguration(model, zero_quat), std::invalid_argument);
  Eigen::VectorXd scaled = q;
  scaled.segment<4>(3) << 0.0, 0.0, 3.0, 4.0;
  normalizeConfiguration(model, scaled);
  EXPECT_NEAR(scaled.segment<4>(3).norm(), 1.0, 1e-15);
  EXPECT_NEAR(scaled[5], 0.6, 1e-15);
  (void)v;
}

INSTANTIATE_TEST_SUITE_P(Trees, ConfigurationTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
