// The swing reference and the contact estimator run in every control tick, so neither may
// touch the heap. Its executable links tests/support/counting_allocator.cpp, which counts heap
// allocations.
#include "control/walking/contact_estimator.hpp"
#include "control/walking/swing_trajectory.hpp"
#include "tests/support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace pushsim::control {
namespace {

using pushsim::testing::allocationsDuring;

TEST(WalkingSwingNoAllocation, TheCounterSeesHeapAllocations) {
  std::vector<double>* grown = nullptr;
  EXPECT_GT(allocationsDuring([&] { grown = new std::vector<double>(100); }), 0);
  delete grown;
}

TEST(WalkingSwingNoAllocation, SwingReferenceAndContactUpdateDoNotAllocate) {
  const SwingDef swing = defaultSwingDef();
  const ContactEstimatorDef contact = defaultContactEstimatorDef();
  SolePose2 from, to;
  to.p_W = {0.3, -0.2};
  to.yaw = 3.0;
  ContactEstimatorState state;
  double sink = 0.0;
  int events = 0;
  const long n = allocationsDuring([&] {
    // a whole swing and its overrun at 1 kHz, with a lift-off and a touchdown
    for (int k = 0; k < 1500; ++k) {
      const double t = 1e-3 * k;
      const SwingReference r = swingReference(swing, from, to, 0.8, t);
      sink += r.p_W.z() + r.v_W.z() + r.a_W.z() + r.yaw + r.isometry().translation().x();
      std::array<FootContactInput, 2> in;
      in[0] = {400.0, stancePlan()};
      in[1] = {t < 0.05 || t >= 0.8 ? 400.0 : 0.0, swingPlan(0.05, 0.8)};
      const ContactEstimate e = updateContacts(contact, state, t, in);
      events += e.event[1].kind != ContactEventKind::None ? 1 : 0;
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(events, 2);  // the loop did the work it was meant to
  EXPECT_NE(sink, 0.0);
}

}  // namespace
}  // namespace pushsim::control
