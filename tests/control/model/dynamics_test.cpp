#include "control/model/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <random>

#include "control/model/configuration.hpp"
#include "control/model/kinematics.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

class DynamicsTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { tree_ = testing::loadCase(GetParam()); }

  // potential energy -m g . c summed over bodies, from the body poses alone [J]
  double potentialEnergy(const Eigen::VectorXd& q) {
    Data data(tree_.model);
    forwardKinematics(tree_.model, data, q);
    double U = 0.0;
    for (std::size_t b = 0; b < tree_.model.bodies.size(); ++b) {
      const SpatialInertia& in = tree_.model.bodies[b].inertia;
      U -= in.mass * tree_.model.gravity_W.dot(data.X_WB[b] * in.p_BCom);
    }
    return U;
  }

  testing::TreeCase tree_;
};

TEST_P(DynamicsTest, MassMatrixIsSymmetricPositiveDefinite) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(20);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::MatrixXd M = crba(model, data, testing::randomConfiguration(model, rng, 3.0));
    EXPECT_LT((M - M.transpose()).norm(), 1e-14 * M.norm());
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
    EXPECT_GT(eig.minCoeff(), 0.0);
    // the base block is the whole robot's inertia: its mass on the translational diagonal
    EXPECT_NEAR(M(0, 0), model.total_mass, 1e-12 * model.total_mass);
    EXPECT_NEAR(M(2, 2), model.total_mass, 1e-12 * model.total_mass);
  }
}

TEST_P(DynamicsTest, BiasAtRestIsGravity) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(21);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd h = nonLinearEffects(model, data, q, Eigen::VectorXd::Zero(model.nv));
  const Eigen::VectorXd g = computeGeneralizedGravity(model, data, q);
  EXPECT_LT((h - g).norm(), 1e-12 * g.norm());
  const Eigen::VectorXd tau = rnea(model, data, q, Eigen::VectorXd::Zero(model.nv),
                                   Eigen::VectorXd::Zero(model.nv));
  EXPECT_LT((tau - g).norm(), 1e-12 * g.norm());
}

TEST_P(DynamicsTest, GravityIsTheGradientOfThePotential) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(22);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd g = computeGeneralizedGravity(model, data, q);
  const double eps = 1e-6;
  for (int k = 0; k < model.nv; ++k) {
    const Eigen::VectorXd dv = Eigen::VectorXd::Unit(model.nv, k);
    const double dU = (potentialEnergy(integrate(model, q, dv, eps)) -
                       potentialEnergy(integrate(model, q, dv, -eps))) / (2 * eps);
    EXPECT_NEAR(g[k], dU, 1e-6 * (1.0 + g.norm())) << "dof " << k;
  }
}

TEST_P(DynamicsTest, KineticEnergyFromBodyVelocities) {
  // 1/2 v^T M v = sum_b 1/2 (m |v_com|^2 + w^T I w), the body velocities by finite differences
  const Model& model = tree_.model;
  Data data(model);
  Data probe_p(model), probe_m(model);
  std::mt19937 rng(23);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 1.5);
  const Eigen::MatrixXd M = crba(model, data, q);
  const double eps = 1e-6;
  forwardKinematics(model, probe_p, integrate(model, q, v, eps));
  forwardKinematics(model, probe_m, integrate(model, q, v, -eps));
  double T = 0.0;
  for (int b = 0; b < data.nb; ++b) {
    const SpatialInertia& in = model.bodies[b].inertia;
    const Eigen::Vector3d vc = (probe_p.X_WB[b] * in.p_BCom - probe_m.X_WB[b] * in.p_BCom) / (2 * eps);
    const Eigen::Vector3d w = testing::rotationDifferenceWorld(probe_m.X_WB[b].linear(),
                                                               probe_p.X_WB[b].linear()) / (2 * eps);
    const Eigen::Matrix3d R = data.X_WB[b].linear();
    T += 0.5 * (in.mass * vc.squaredNorm() + w.dot(R * in.I_Com * R.transpose() * w));
  }
  EXPECT_NEAR(0.5 * v.dot(M * v), T, 1e-7 * (1.0 + T));
}

TEST_P(DynamicsTest, InverseDynamicsIsMassTimesAccelerationPlusBias) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(24);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
  const Eigen::VectorXd a = testing::randomVector(model.nv, rng, 3.0);
  const Eigen::MatrixXd M = crba(model, data, q);
  const Eigen::VectorXd h = nonLinearEffects(model, data, q, v);
  const Eigen::VectorXd tau = rnea(model, data, q, v, a);
  EXPECT_LT((tau - (M * a + h)).norm(), 1e-12 * tau.norm());
}

TEST_P(DynamicsTest, InverseThenForwardDynamicsRoundTrips) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(25);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
    const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
    // generalized: a -> rnea -> forward -> a
    const Eigen::VectorXd a = testing::randomVector(model.nv, rng, 3.0);
    const Eigen::VectorXd f = rnea(model, data, q, v, a);
    ASSERT_TRUE(forwardDynamicsGeneralized(model, data, q, v, f));
    EXPECT_LT((data.qdd - a).norm(), 1e-10 * a.norm());
    // joint torques only: the base is then unactuated, rnea must give it zero force
    const Eigen::VectorXd tau = testing::randomVector(model.nj, rng, 20.0);
    ASSERT_TRUE(forwardDynamics(model, data, q, v, tau));
    const Eigen::VectorXd qdd = data.qdd;
    const Eigen::VectorXd f2 = rnea(model, data, q, v, qdd);
    const double scale = tau.norm() + computeGeneralizedGravity(model, data, q).norm();
    EXPECT_LT(f2.head<6>().norm(), 1e-10 * scale);
    EXPECT_LT((f2.tail(model.nj) - tau).norm(), 1e-10 * scale);
  }
}

TEST_P(DynamicsTest, ComputeAllTermsMatchesTheSeparateAlgorithms) {
  const Model& model = tree_.model;
  Data data(model), other(model);
  std::mt19937 rng(26);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
  computeAllTerms(model, data, q, v);
  EXPECT_LT((data.M - crba(model, other, q)).norm(), 1e-12 * data.M.norm());
  EXPECT_LT((data.h - nonLinearEffects(model, other, q, v)).norm(), 1e-12 * data.h.norm());
  EXPECT_LT((data.g - computeGeneralizedGravity(model, other, q)).norm(), 1e-12 * data.g.norm());
}

TEST_P(DynamicsTest, CoriolisMatrixGivesBiasAndSkewSymmetry) {
  const Model& model = tree_.model;
  Data data(model), probe(model);
  std::mt19937 rng(27);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
    const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
    const Eigen::MatrixXd C = computeCoriolisMatrix(model, data, q, v);
    const Eigen::VectorXd hc = data.h - data.g;
    EXPECT_LT((C * v - hc).norm(), 1e-11 * (1.0 + hc.norm()));
    // Mdot along the motion by central differences
    const double eps = 1e-6;
    const Eigen::MatrixXd Mp = crba(model, probe, integrate(model, q, v, eps));
    const Eigen::MatrixXd Mm = crba(model, probe, integrate(model, q, v, -eps));
    const Eigen::MatrixXd Mdot = (Mp - Mm) / (2 * eps);
    const Eigen::MatrixXd N = Mdot - 2 * C;
    EXPECT_LT((N + N.transpose()).norm(), 1e-6 * (1.0 + Mdot.norm()));
    // the power balance that any valid C satisfies, straight from h: v^T Mdot v = 2 v^T (h - g)
    EXPECT_NEAR(v.dot(Mdot * v), 2 * v.dot(hc), 1e-6 * (1.0 + std::abs(v.dot(Mdot * v))));
  }
}

TEST_P(DynamicsTest, AWrongSizeThrows) {
  const Model& model = tree_.model;
  Data data(model);
  const Eigen::VectorXd q = neutral(model);
  EXPECT_THROW(rnea(model, data, q, Eigen::VectorXd::Zero(model.nv), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  EXPECT_THROW(forwardDynamics(model, data, q, Eigen::VectorXd::Zero(model.nv),
                               Eigen::VectorXd::Zero(model.nv)),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Trees, DynamicsTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
