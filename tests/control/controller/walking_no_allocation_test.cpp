// walking_lqr's step never touches the heap (Controller::step's contract), through every phase
// of a walk: the sensor stream of a real walk (recorded from SimLoop, outside the count) is
// replayed into a second controller, whose every step is counted.
// Its executable links tests/support/counting_allocator.cpp, which counts heap allocations.
#include <gtest/gtest.h>

#include <vector>

#include "app/runner/sim_loop.hpp"
#include "control/controller/walking_controller.hpp"
#include "engine/scenario/controller_context.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/counting_allocator.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::control {
namespace {

using pushsim::testing::allocationsDuring;

// the walk with a planner and a stabilizer: 0 preview, 1 mpc; 0 lqr, 1 id_qp
void expectAllocationFreeWalk(double planner, double stabilizer) {
  engine::Scenario s = engine::loadScenario(pushsim::testing::sourcePath("scenarios/walk_in_place.yaml"));
  s.duration = 4.0;  // the start, three lift-offs (1.5, 2.6, 3.7 s) and two touchdowns
  s.controller.params["planner"] = Eigen::VectorXd::Constant(1, planner);
  s.controller.params["stabilizer"] = Eigen::VectorXd::Constant(1, stabilizer);
  std::vector<Sensors> stream;
  {
    app::SimLoop loop(s);
    while (!loop.finished()) {
      Sensors in;
      in.t = loop.time();
      in.q = loop.record().q;
      in.v = loop.record().v;
      in.left_foot_normal_force = loop.world().contacts().left_foot.normal_force;
      in.right_foot_normal_force = loop.world().contacts().right_foot.normal_force;
      stream.push_back(std::move(in));
      loop.tick();
    }
    ASSERT_FALSE(loop.fall().fell);
  }
  WalkingController c(engine::controllerContext(s), s.controller.params);
  Command cmd;
  cmd.tau.resize(s.model->nj);
  c.step(stream[0], cmd);  // warm-up outside the count
  long allocations = 0;
  int liftoffs = 0;
  SupportState last = c.phase().support;
  for (std::size_t k = 1; k < stream.size(); ++k) {
    const long n = allocationsDuring([&] { c.step(stream[k], cmd); });
    allocations += n;
    if (n > 0) ADD_FAILURE() << n << " allocations at t = " << stream[k].t << " s, support "
                             << toString(c.phase().support) << ", steps landed " << c.phase().steps_landed;
    if (last == SupportState::Double && c.phase().support != SupportState::Double) ++liftoffs;
    last = c.phase().support;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(liftoffs, 3);  // the replay walked the same phases
  EXPECT_EQ(c.phase().steps_landed, 2);
  EXPECT_TRUE(cmd.tau.allFinite());
}

TEST(WalkingNoAllocation, EveryTickOfAWalkIsAllocationFree) { expectAllocationFreeWalk(0.0, 0.0); }

// the MPC solves every 100th tick, the ID-QP every tick (a recovery walk from standing, an
// event like a replan, is the one tick that allocates its new plan; it does not happen here)
TEST(WalkingNoAllocation, WithTheMpcAndTheIdQpEveryTickIsAllocationFree) { expectAllocationFreeWalk(1.0, 1.0); }

}  // namespace
}  // namespace pushsim::control
