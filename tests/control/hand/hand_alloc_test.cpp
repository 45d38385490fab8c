// The hand-contact solvers are meant for the control loop: no heap allocation once their
// workspaces exist (allocations counted by tests/control/qp/malloc_counter.cpp).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "control/hand/contact_selection.hpp"
#include "control/hand/force_qp1.hpp"
#include "control/hand/force_qp2.hpp"
#include "control/hand/force_qp2_exact.hpp"
#include "tests/control/hand/hand_test_support.hpp"
#include "tests/control/qp/malloc_counter.hpp"

namespace pushsim::control {
namespace {

TEST(HandAllocation, SolvesAndSelectionDoNotAllocate) {
  if (!pushsim::testing::kMallocCounting)
    GTEST_SKIP() << "malloc is owned by the address sanitizer";
  std::mt19937_64 rng(60);
  const HandDef def;
  std::vector<testing::RandomHandCase> cases;
  for (int i = 0; i < 200; ++i) cases.push_back(testing::randomHandCase(rng));
  std::vector<HorizonStep> steps(16);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    steps[k].com = cases[k].com;
    steps[k].dZ = cases[0].dZ;
  }
  std::vector<ContactCandidate> cands;
  for (int i = 0; i < 40; ++i) cands.push_back(cases[static_cast<std::size_t>(i)].contact);
  Qp2Workspace w2 = makeQp2Workspace();
  Qp2ExactWorkspace wx = makeQp2ExactWorkspace();
  ContactSelection sel = makeContactSelection(16);
  const SlackBox box;
  int optimal[3] = {0, 0, 0};
  HandStatus selected[3] = {};
  long allocations = -1;
  {
    pushsim::testing::AllocationCounter counter;
    for (const testing::RandomHandCase& c : cases) {
      optimal[0] += solveQp1(def, c.com, c.dZ, c.contact).status == HandStatus::Optimal;
      optimal[1] += solveQp2McCormick(def, c.com, c.dZ, box, c.contact, w2).force.status ==
                    HandStatus::Optimal;
      optimal[2] +=
          solveQp2Exact(def, c.com, c.dZ, box, c.contact, wx).status == HandStatus::Optimal;
    }
    int m = 0;
    for (ForceModel model : {ForceModel::Qp1, ForceModel::Qp2Exact, ForceModel::Qp2McCormick}) {
      selectContact(
          def, {model, true}, steps, cands, [](int i) { return i % 3 != 0; }, sel);
      selected[m++] = sel.status;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(optimal[0], 20);
  EXPECT_GT(optimal[1], optimal[0]);
  EXPECT_EQ(optimal[2], optimal[1]);
  for (HandStatus s : selected) EXPECT_NE(s, HandStatus::InvalidInput);
}

}  // namespace
}  // namespace pushsim::control
