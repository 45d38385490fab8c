// Proves that solveQp() performs no heap allocation once its workspace and result exist.
// Eigen allocates with malloc (not operator new), so this executable replaces the C
// allocator itself: every malloc/calloc/realloc/memalign is counted, then forwarded to
// glibc. operator new in libstdc++ calls malloc, so it is counted too.
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "control/qp/qp_solver.hpp"
#include "tests/control/qp/qp_test_support.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define PUSHSIM_COUNT_MALLOC 0
#else
#define PUSHSIM_COUNT_MALLOC 1
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void noteAllocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

#if PUSHSIM_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  noteAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  noteAllocation();
  return __libc_calloc(n, size);
}
void* realloc(void* ptr, std::size_t size) {
  noteAllocation();
  return __libc_realloc(ptr, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  noteAllocation();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : ENOMEM;
}
}
#endif

namespace pushsim::control {
namespace {

// counts allocations in a scope
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations.store(0);
    g_counting.store(true);
  }
  ~AllocationCounter() { g_counting.store(false); }
  long count() const { return g_allocations.load(); }
};

TEST(QpSolverAllocation, TheCounterSeesEigenAndStdAllocations) {
  if (!PUSHSIM_COUNT_MALLOC) GTEST_SKIP() << "malloc is owned by the address sanitizer";
  long eigen_count = 0;
  long std_count = 0;
  {
    AllocationCounter counter;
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
  if (!PUSHSIM_COUNT_MALLOC) GTEST_SKIP() << "malloc is owned by the address sanitizer";
  std::mt19937_64 rng(3);
  // a single workspace for the largest problem; problems and results built up front
  const QpDims max_dims{200, 40, 200};
  QpWorkspace ws = makeQpWorkspace(max_dims);
  std::vector<QpProblem> problems;
  for (int i = 0; i < 6; ++i) problems.push_back(testing::randomFeasibleProblem(rng, {5 + 39 * i, i * 8, 40 * i}));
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
    AllocationCounter counter;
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

}  // namespace
}  // namespace pushsim::control
