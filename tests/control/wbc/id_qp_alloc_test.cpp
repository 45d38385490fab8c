// The 1 kHz solve allocates nothing: in each support state, warm and cold, with every task on,
// through a contact switch, and on the failure paths.
#include <gtest/gtest.h>

#include "control/wbc/id_qp.hpp"
#include "tests/control/wbc/id_qp_test_support.hpp"
#include "tests/support/counting_allocator.hpp"

namespace pushsim::control {
namespace {

TEST(IdQpNoAllocation, SolvesAllocateNothing) {
  testing::IdQpFixture f;
  const SupportState order[] = {SupportState::Double, SupportState::Left, SupportState::Double,
                                SupportState::Right, SupportState::Right, SupportState::Double};
  struct Tick {
    SupportState support;
    Eigen::VectorXd q, v;
    IdQpReferences refs;
  };
  std::vector<Tick> ticks;
  unsigned seed = 1;
  for (const SupportState s : order) {
    const char* name = s == SupportState::Double ? "stand_centered" : s == SupportState::Left ? "one_foot_left"
                                                                                              : "one_foot_right";
    Tick t{s, f.posture(name), Eigen::VectorXd(), IdQpReferences()};
    t.v = testing::restingSoleVelocity(f.model, f.idm, t.q, s, seed++, 0.3);
    t.refs = holdReferences(f.model, f.idm, t.q);
    t.refs.targets.a_WCom = Eigen::Vector3d(0.0, 4.0, 0.3);  // clipped: inequality rows active
    t.refs.hand_active = true;
    ticks.push_back(t);
  }
  Eigen::VectorXd q_bad = ticks[0].q;
  q_bad[9] = std::nan("");
  IdQpDef infeasible = f.def;
  infeasible.effort_fraction = 1e-6;
  infeasible.contact.min_force = 5000.0;
  int ok = 0;
  const long allocations = pushsim::testing::allocationsDuring([&] {
    for (int round = 0; round < 3; ++round) {
      for (const Tick& t : ticks) {
        ok += solveIdQp(f.model, f.idm, f.def, f.ws, t.support, t.q, t.v, t.refs, f.out) == IdQpStatus::Ok;
        ok += solveIdQp(f.model, f.idm, f.def, f.ws, t.support, t.q, t.v, t.refs, f.out) == IdQpStatus::Ok;
        resetIdQpWarmStart(f.ws);
      }
    }
    solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q_bad, ticks[0].v, ticks[0].refs, f.out);
    solveIdQp(f.model, f.idm, infeasible, f.ws, SupportState::Double, ticks[0].q, ticks[0].v, ticks[0].refs, f.out);
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(ok, 36);
  EXPECT_EQ(f.out.status, IdQpStatus::Infeasible);
}

}  // namespace
}  // namespace pushsim::control
