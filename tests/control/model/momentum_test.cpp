#include "control/model/momentum.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

class MomentumTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { tree_ = testing::loadCase(GetParam()); }
  testing::TreeCase tree_;
};

TEST_P(MomentumTest, MassAndCenterOfMass) {
  const Model& model = tree_.model;
  Data data(model), other(model);
  std::mt19937 rng(40);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng);
  double mass = 0.0;
  for (const Body& b : model.bodies) mass += b.inertia.mass;
  const Eigen::Vector3d c = centerOfMass(model, other, q);
  EXPECT_NEAR(other.mass, mass, 1e-12 * mass);
  computeAllTerms(model, data, q, v);
  EXPECT_NEAR(data.mass, model.total_mass, 1e-12 * mass);
  EXPECT_LT((data.p_WCom - c).norm(), 1e-12);
}

TEST_P(MomentumTest, ComJacobianIsTheDerivativeOfTheCom) {
  const Model& model = tree_.model;
  Data data(model), probe(model);
  std::mt19937 rng(41);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::Matrix3Xd J = jacobianCenterOfMass(model, data, q);
  const double eps = 1e-6;
  for (int k = 0; k < model.nv; ++k) {
    const Eigen::VectorXd dv = Eigen::VectorXd::Unit(model.nv, k);
    const Eigen::Vector3d cp = centerOfMass(model, probe, integrate(model, q, dv, eps));
    const Eigen::Vector3d cm = centerOfMass(model, probe, integrate(model, q, dv, -eps));
    EXPECT_LT((J.col(k) - (cp - cm) / (2 * eps)).norm(), 1e-8) << "dof " << k;
  }
}

TEST_P(MomentumTest, CentroidalMomentumIsTheSumOfLinkMomentaAboutTheCom) {
  const Model& model = tree_.model;
  Data data(model), probe_p(model), probe_m(model);
  std::mt19937 rng(42);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
    const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
    computeCentroidalDynamics(model, data, q, v);
    // link velocities from finite differences of the poses, not from the spatial algebra
    const double eps = 1e-6;
    forwardKinematics(model, probe_p, integrate(model, q, v, eps));
    forwardKinematics(model, probe_m, integrate(model, q, v, -eps));
    Eigen::Vector3d l = Eigen::Vector3d::Zero();
    Eigen::Vector3d k = Eigen::Vector3d::Zero();
    for (int b = 0; b < data.nb; ++b) {
      const SpatialInertia& in = model.bodies[b].inertia;
      const Eigen::Vector3d cb = data.X_WB[b] * in.p_BCom;
      const Eigen::Vector3d vc = (probe_p.X_WB[b] * in.p_BCom - probe_m.X_WB[b] * in.p_BCom) / (2 * eps);
      const Eigen::Vector3d w = testing::rotationDifferenceWorld(probe_m.X_WB[b].linear(),
                                                                 probe_p.X_WB[b].linear()) / (2 * eps);
      const Eigen::Matrix3d R = data.X_WB[b].linear();
      l += in.mass * vc;
      k += (cb - data.p_WCom).cross(in.mass * vc) + R * in.I_Com * R.transpose() * w;
    }
    const Vector6d AGv = data.A_G * v;
    EXPECT_LT((AGv.head<3>() - l).norm(), 1e-7 * (1.0 + l.norm()));
    EXPECT_LT((AGv.tail<3>() - k).norm(), 1e-7 * (1.0 + k.norm()));
    EXPECT_LT((data.h_G - AGv).norm(), 1e-12 * (1.0 + AGv.norm()));
    EXPECT_LT((data.v_WCom - data.J_Com * v).norm(), 1e-12 * (1.0 + data.v_WCom.norm()));
    EXPECT_LT((data.J_Com - data.A_G.topRows<3>() / data.mass).norm(), 1e-14 * data.J_Com.norm());
  }
}

TEST_P(MomentumTest, AdotVIsTheDriftOfTheCentroidalMomentum) {
  const Model& model = tree_.model;
  Data data(model), probe(model);
  std::mt19937 rng(43);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
  computeCentroidalDynamics(model, data, q, v);
  const double eps = 1e-6;
  computeCentroidalDynamics(model, probe, testing::flowConstantVelocity(model, q, v, eps), v);
  const Vector6d hp = probe.h_G;
  computeCentroidalDynamics(model, probe, testing::flowConstantVelocity(model, q, v, -eps), v);
  const Vector6d hm = probe.h_G;
  const Vector6d fd = (hp - hm) / (2 * eps);
  EXPECT_LT((data.dA_G_v - fd).norm(), 1e-6 * (1.0 + fd.norm()));
}

TEST_P(MomentumTest, MomentumRateEqualsTheExternalWrenchOfInverseDynamics) {
  // the base wrench of rnea is the only external force besides gravity, so
  // A_G a + Adot v = (F + m g; moment of F about the CoM)
  const Model& model = tree_.model;
  Data data(model), other(model);
  std::mt19937 rng(44);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
  const Eigen::VectorXd a = testing::randomVector(model.nv, rng, 3.0);
  computeCentroidalDynamics(model, data, q, v);
  const Eigen::VectorXd f = rnea(model, other, q, v, a);
  const Eigen::Matrix3d R = other.X_WB[0].linear();
  const Eigen::Vector3d F = R * f.head<3>();
  const Eigen::Vector3d n_B = R * f.segment<3>(3);
  const Eigen::Vector3d p_WB = other.X_WB[0].translation();
  Vector6d expected;
  expected.head<3>() = F + model.total_mass * model.gravity_W;
  expected.tail<3>() = n_B + (p_WB - data.p_WCom).cross(F);
  const Vector6d rate = data.A_G * a + data.dA_G_v;
  EXPECT_LT((rate - expected).norm(), 1e-10 * (1.0 + expected.norm()));
}

INSTANTIATE_TEST_SUITE_P(Trees, MomentumTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
