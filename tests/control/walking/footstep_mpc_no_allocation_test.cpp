// The footstep MPC's solve and its 1 kHz read never touch the heap: the walking controller
// calls them in its tick. Its executable links tests/support/counting_allocator.cpp, which
// counts heap allocations.
#include <gtest/gtest.h>

#include <utility>

#include "control/walking/footstep_mpc.hpp"
#include "tests/control/walking/footstep_mpc_test_support.hpp"
#include "tests/support/counting_allocator.hpp"

namespace pushsim::control {
namespace {

using pushsim::testing::allocationsDuring;

// a walk on the model beside a wall, with warm starts, a step frozen before each touchdown,
// N_D changing and a push that needs slack: every branch of the solve, counted, along x (two
// axis QPs), along a heading (the same in the heading's frame) and with splayed feet (the
// whole QP)
class FootstepMpcNoAllocationWalk : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(FootstepMpcNoAllocationWalk, SolveAndReadDoNotAllocate) {
  const auto [heading, splay] = GetParam();
  const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  const Eigen::Rotation2Dd R(heading);
  testing::MpcWalker w(mpc, SolePose2{R * Eigen::Vector2d(0.0, 0.1), heading + splay},
                       SolePose2{R * Eigen::Vector2d(0.0, -0.1), heading - splay},
                       Eigen::Vector2d::Zero(), 0.5);
  w.heading = heading;
  w.splay = splay;
  w.in.v_WComRef = R * Eigen::Vector2d(0.2, 0.0);
  w.in.wall = WallLine{R * Eigen::Vector2d(0.0, 0.6), R * Eigen::Vector2d(0.0, -1.0)};
  w.freeze_before = 0.2;
  // the first solve outside the count (nothing is lazily sized, but keep the count to ticks)
  w.tick();
  Eigen::Vector2d p_sum = Eigen::Vector2d::Zero();
  int optimal = 0, with_slack = 0;
  const long n = allocationsDuring([&] {
    for (int k = 0; k < 60; ++k) {
      w.prepare();
      w.in.fixed_slack_samples = k % 5;
      if (k == 30) w.in.x0_W.row(1) += (R * Eigen::Vector2d(0.0, 1.0)).transpose();  // a push
      w.solve();
      optimal += w.res.status == FootstepMpcStatus::Optimal;
      with_slack += w.res.max_slack > 1e-3;
      for (int i = 0; i <= 100; i += 10) {
        p_sum += footstepMpcReferenceAt(mpc, w.res, 1e-3 * i).p_WCom;
      }
      w.advance();
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(optimal, 60);
  EXPECT_GT(with_slack, 0);
  EXPECT_TRUE(p_sum.allFinite());
}

INSTANTIATE_TEST_SUITE_P(AlongXAlongAHeadingSplayed, FootstepMpcNoAllocationWalk,
                         ::testing::Values(std::pair{0.0, 0.0}, std::pair{0.4, 0.0},
                                           std::pair{0.0, 0.1}));

// failures are statuses without allocation too
TEST(FootstepMpcNoAllocation, InfeasibleAndInvalidSolvesDoNotAllocate) {
  const FootstepMpc mpc = makeFootstepMpc(defaultFootstepMpcDef());
  FootstepMpcWorkspace ws = makeFootstepMpcWorkspace(mpc);
  FootstepMpcResult r = makeFootstepMpcResult(mpc);
  FootstepMpcInput in = makeFootstepMpcInput(mpc);
  in.sole[0] = SolePose2{{0.0, 0.1}, 0.0};
  in.sole[1] = SolePose2{{0.0, -0.1}, 0.0};
  in.x0_W.col(1) << 0.1, 1.5, 0.0;
  const double tt[] = {0.3, 1.4};
  setWalkingSchedule(mpc, Side::Left, tt, in);
  in.fixed_slack_samples = mpc.def.samples;
  FootstepMpcStatus infeasible = FootstepMpcStatus::Optimal;
  FootstepMpcStatus invalid = FootstepMpcStatus::Optimal;
  const long n = allocationsDuring([&] {
    solveFootstepMpc(mpc, in, ws, r);
    infeasible = r.status;
    in.support(3) = 7;
    solveFootstepMpc(mpc, in, ws, r);
    invalid = r.status;
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(infeasible, FootstepMpcStatus::Infeasible);
  EXPECT_EQ(invalid, FootstepMpcStatus::InvalidInput);
}

}  // namespace
}  // namespace pushsim::control
