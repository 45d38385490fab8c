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
    int expected_ancestor = data.dof_parent[k];
    for (int s = data.ancestor_begin[k]; s < data.ancestor_begin[k + 1]; ++s) {
      // the stored pattern is the path to the root, nearest first
      EXPECT_EQ(data.ancestors[s], expected_ancestor);
      expected_ancestor = data.dof_parent[expected_ancestor];
      L(k, data.ancestors[s]) = data.L_values[s];
    }
    EXPECT_EQ(expected_ancestor, -1);
  }
  EXPECT_LT((data.D.cwiseProduct(data.Dinv) - Eigen::VectorXd::Ones(model.nv)).norm(), 1e-14);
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
