// The lookups a 1 kHz controller and a preview controller make into a gait timeline run
// without touching the heap once the timeline exists.
// Its executable links tests/support/counting_allocator.cpp, which counts heap allocations.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/walking/gait_timeline.hpp"
#include "control/walking/zmp_reference.hpp"
#include "tests/control/walking/walking_test_support.hpp"
#include "tests/support/counting_allocator.hpp"

namespace pushsim::control {
namespace {

using pushsim::testing::allocationsDuring;

TEST(PlanNoAllocation, TheCounterSeesHeapAllocations) {
  std::vector<double>* grown = nullptr;
  EXPECT_GT(allocationsDuring([&] { grown = new std::vector<double>(100); }), 0);
  delete grown;
}

TEST(PlanNoAllocation, TimelineLookupsAndTheZmpWindowAllocateNothing) {
  const auto start = testing::standStart();
  GaitTiming timing;
  timing.t_start = 0.5;
  const GaitTimeline tl =
      makeGaitTimeline(walkStraight(start.data(), 8, 0.2, 0.2, Side::Left, timing));
  const ZmpReferenceDef def;
  Eigen::Matrix2Xd window(2, 1600);
  double sink = 0.0;
  int hint = 0;
  const long count = allocationsDuring([&] {
    for (double t = -1.0; t < tl.t_end + 1.0; t += 0.001) {
      hint = phaseIndexFrom(tl, hint, t);
      sink += phaseIndexAt(tl, t) + hint;
      sink += inStanceAt(tl, t, Side::Left) + swingProgressAt(tl, t) + nextTouchdownAt(tl, t);
      sink += swingSideAt(tl, t).has_value();
      sink += zmpReferenceAt(tl, def, t).sum() + zmpReferenceRateAt(tl, def, t).sum();
    }
    for (double t0 = -1.0; t0 < tl.t_end; t0 += 0.5) {
      zmpReferenceWindow(tl, def, t0, 0.005, window);
      sink += window(1, 1599);
    }
  });
  EXPECT_EQ(count, 0);
  // the results are used (and none is NaN; the touchdown after the last one is +inf)
  EXPECT_FALSE(std::isnan(sink));
}

}  // namespace
}  // namespace pushsim::control
