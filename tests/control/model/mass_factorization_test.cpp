#include "control/model/mass_factorization.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

class MassFactorizationTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { tree_ = testing::loadCase(GetParam()); }
  testing::TreeCase tree_;
};

TEST_P(MassFactorizationTest, ReproducesMAndKeepsTheTreeSparsity) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(30);
  crba(model, data, testing::randomConfiguration(model, rng, 2.0));
  ASSERT_TRUE(factorizeMassMatrix(model, data));
  // unit lower triangular L with non-zeros only towards ancestors
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(model.nv, model.nv);
  for (int k = 0; k < model.nv; ++k) {
    for (int i = data.dof_parent[k]; i >= 0; i = data.dof_parent[i]) L(k, i) = data.L(k, i);
  }
  for (int k = 0; k < model.nv; ++k) {
    for (int i = 0; i < k; ++i) {
      bool ancestor = false;
      for (int j = data.dof_parent[k]; j >= 0; j = data.dof_parent[j]) ancestor |= j == i;
      if (!ancestor) {
        EXPECT_EQ(data.L(k, i), 0.0) << k << "," << i;
      }
    }
  }
  const Eigen::MatrixXd D = data.Dinv.cwiseInverse().asDiagonal();
  EXPECT_LT((L.transpose() * D * L - data.M).norm(), 1e-13 * data.M.norm());
}

TEST_P(MassFactorizationTest, SolveMatchesADenseSolve) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(31);
  crba(model, data, testing::randomConfiguration(model, rng, 2.0));
  ASSERT_TRUE(factorizeMassMatrix(model, data));
  const Eigen::VectorXd b = testing::randomVector(model.nv, rng, 10.0);
  Eigen::VectorXd x = b;
  solveMassInPlace(data, x);
  const Eigen::VectorXd expected = data.M.llt().solve(b);
  EXPECT_LT((x - expected).norm(), 1e-10 * expected.norm());
  EXPECT_LT((data.M * x - b).norm(), 1e-12 * b.norm() * data.M.norm());
}

TEST_P(MassFactorizationTest, NonPositiveDefiniteMatrixIsReported) {
  const Model& model = tree_.model;
  Data data(model);
  crba(model, data, Eigen::VectorXd(neutral(model)));
  data.M(model.nv - 1, model.nv - 1) = -1.0;
  const int warnings = data.numeric_warnings;
  EXPECT_FALSE(factorizeMassMatrix(model, data));
  EXPECT_EQ(data.numeric_warnings, warnings + 1);
}

INSTANTIATE_TEST_SUITE_P(Trees, MassFactorizationTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
