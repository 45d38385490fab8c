// The preview step and the interpolated read never touch the heap (their contract: they run
// in the 1 kHz tick). Its executable links tests/support/counting_allocator.cpp, which counts
// heap allocations.
#include <gtest/gtest.h>

#include <vector>

#include "control/walking/zmp_preview.hpp"
#include "tests/support/counting_allocator.hpp"

namespace pushsim::control {
namespace {

using pushsim::testing::allocationsDuring;

TEST(ZmpPreviewNoAllocation, TheCounterSeesHeapAllocations) {
  EXPECT_GT(allocationsDuring([] { delete new std::vector<double>(100); }), 0);
#if PUSHSIM_COUNT_MALLOC
  EXPECT_GT(allocationsDuring([] {
              Eigen::VectorXd x(50);
              x.setZero();
            }),
            0);
#endif
}

// a stored reference trajectory, each step reading its window as a block of it (the way a
// walking planner hands it over), at both rates of the benchmark
TEST(ZmpPreviewNoAllocation, StepAndReadDoNotAllocate) {
  for (const auto& [T, N] : {std::pair{0.005, 320}, std::pair{0.001, 1600}}) {
    ZmpPreviewDef def = defaultZmpPreviewDef();
    def.com_height = 0.78;
    def.period = T;
    def.preview_samples = N;
    const ZmpPreviewGains g = designZmpPreview(def);
    ASSERT_EQ(g.status, ZmpPreviewStatus::Ok) << g.message;
    const int steps = 500;
    Eigen::Matrix2Xd ref(2, steps + N + 1);
    for (int k = 0; k < ref.cols(); ++k) {
      ref.col(k) << 0.1 * (k / 200), (k / 200) % 2 == 0 ? 0.1 : -0.1;
    }
    ZmpPreviewState s = initialZmpPreviewState(g, Eigen::Vector2d::Zero());
    Eigen::Vector2d p_sum = Eigen::Vector2d::Zero();
    const long n = allocationsDuring([&] {
      for (int k = 0; k < steps; ++k) {
        stepZmpPreview(g, s, ref.middleCols(k, N + 1));
        for (int i = 0; i < 5; ++i) p_sum += zmpPreviewReferenceAt(g, s, 0.2 * i * T).p_WCom;
      }
    });
    EXPECT_EQ(n, 0) << "T = " << T;
    EXPECT_TRUE(p_sum.allFinite());
    EXPECT_GT(p_sum.norm(), 0.0);
  }
}

}  // namespace
}  // namespace pushsim::control
