// Proves that solveQp() performs no heap allocation once its workspace and result exist
// (allocations are counted by malloc_counter.cpp, which replaces malloc).
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "control/qp/qp_solver.hpp"
#include "tests/control/qp/malloc_counter.hpp"
#include "tests/control/qp/qp_test_support.hpp"

namespace pushsim::control {
namespace {

TEST(QpSolverAllocation, TheCounterSeesEigenAndStdAllocations) {
  if (!pushsim::testing::kMallocCounting)
    GTEST_SKIP() << "malloc is owned by the address sanitizer";
  long eigen_count = 0;
  long std_count = 0;
  {
    pushsim::testing::AllocationCounter counter;
    Eigen::VectorXd v(64);
    v.setZero();
    eigen_count = counter.count();
    std::vector<int> w(10);
    std_count = counter.count() - eigen_count;
    EXPECT_EQ(v.size() + static_cast<long>(w.size()), 74);
  }
  EXPECT_GE(eigen_count, 1);
  EXPECT_GE(std_count, 1);
}

TEST(QpSolverAllocation, SolvesDoNotAllocate) {
  if (!pushsim::testing::kMallocCounting)
    GTEST_SKIP() << "malloc is owned by the address sanitizer";
  std::mt19937_64 rng(3);
  // a single workspace for the largest problem; problems and results built up front
  const QpDims max_dims{200, 40, 200};
  QpWorkspace ws = makeQpWorkspace(max_dims);
  std::vector<QpProblem> problems;
  for (int i = 0; i < 6; ++i)
    problems.push_back(testing::randomFeasibleProblem(rng, {5 + 39 * i, i * 8, 40 * i}));
  problems.push_back(testing::randomFeasibleProblem(rng, max_dims));
  // infeasible, not convex and invalid variants
  QpProblem infeasible = makeQpProblem({3, 0, 2});
  infeasible.C_in << 1, 0, 0, -1, 0, 0;
  infeasible.d_in << 1, 0;
  problems.push_back(infeasible);
  QpProblem indefinite = makeQpProblem({3, 0, 0});
  indefinite.H(2, 2) = -1.0;
  problems.push_back(indefinite);
  QpProblem nan_input = problems[2];
  nan_input.g(0) = std::numeric_limits<double>::quiet_NaN();
  problems.push_back(nan_input);
  std::vector<QpResult> results;
  for (const QpProblem& p : problems) results.push_back(makeQpResult(dimsOf(p)));
  std::vector<QpStatus> cold(problems.size());
  std::vector<QpStatus> warm(problems.size());
  std::vector<int> warm_iterations(problems.size());

  long allocations = -1;
  {
    pushsim::testing::AllocationCounter counter;
    for (std::size_t i = 0; i < problems.size(); ++i) {
      solveQp(problems[i], defaultQpSettings(), ws, results[i]);
      cold[i] = results[i].status;
      solveQp(problems[i], defaultQpSettings(), ws, results[i],
              std::span<const int>(results[i].active.data(), results[i].n_active));
      warm[i] = results[i].status;
      warm_iterations[i] = results[i].iterations;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  // the solves did real work: the optimal ones were optimal both times
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(cold[i], QpStatus::Optimal) << i;
    EXPECT_EQ(warm[i], QpStatus::Optimal) << i;
    EXPECT_EQ(warm_iterations[i], 0) << i;
  }
  EXPECT_EQ(cold[7], QpStatus::Infeasible);
  EXPECT_EQ(cold[8], QpStatus::NotPositiveDefinite);
  EXPECT_EQ(cold[9], QpStatus::InvalidInput);
  const testing::KktResiduals k = testing::kktResiduals(problems[6], results[6]);
  EXPECT_LE(k.stationarity, 1e-7);
  EXPECT_LE(k.primal, 1e-8);
}

TEST(QpSolverAllocation, FactorAndFactoredSolvesDoNotAllocate) {
  if (!pushsim::testing::kMallocCounting)
    GTEST_SKIP() << "malloc is owned by the address sanitizer";
  std::mt19937_64 rng(7);
  const QpDims dims{60, 4, 80};
  const QpProblem p = testing::randomFeasibleProblem(rng, dims);
  Eigen::MatrixXd big = Eigen::MatrixXd::Identity(70, 70);
  big.topLeftCorner(60, 60) = p.H;
  QpHessianFactor f = makeQpHessianFactor(60);
  QpWorkspace ws = makeQpWorkspace(dims);
  QpResult r = makeQpResult(dims);
  bool pd = false;
  long allocations = -1;
  {
    pushsim::testing::AllocationCounter counter;
    pd = factorQpHessian(big.topLeftCorner(60, 60), defaultQpSettings(), f);
    solveQpFactored(p, f, defaultQpSettings(), ws, r);
    solveQpFactored(p, f, defaultQpSettings(), ws, r,
                    std::span<const int>(r.active.data(), r.n_active));
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(pd);
  EXPECT_EQ(r.status, QpStatus::Optimal);
  EXPECT_EQ(r.iterations, 0);
}

}  // namespace
}  // namespace pushsim::control
