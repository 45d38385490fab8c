// The per-tick path of the actuator model (sensing + torque loop) allocates nothing
// (allocations are counted by tests/control/qp/malloc_counter.cpp, which replaces malloc).
#include <gtest/gtest.h>

#include <cmath>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"
#include "control/actuator/torque_loop_presets.hpp"
#include "tests/control/qp/malloc_counter.hpp"

namespace pushsim::control {
namespace {

TEST(TorqueLoopAllocation, ATickAllocatesNothing) {
  if (!pushsim::testing::kMallocCounting) GTEST_SKIP() << "allocation counting is off under ASan";
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(31, 150.0);
  for (const TorqueLoopDef& def :
       {eq21TorqueLoopDef(limit), eq22TorqueLoopDef(limit), idealTorqueSourceDef(limit)}) {
    const JointSensingDef sensing;
    TorqueLoopState loop = makeTorqueLoopState(def);
    JointSensingState sense = makeJointSensingState(sensing, 31);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(31), qd = q, tau = q;
    long allocations = 0;
    {
      const pushsim::testing::AllocationCounter counter;
      for (int k = 0; k < 200; ++k) {
        for (int i = 0; i < 31; ++i) {
          q[i] = 0.2 * std::sin(0.01 * k + i);
          qd[i] = 2.0 * std::cos(0.01 * k + i);
          tau[i] = 30.0 * std::sin(0.03 * k);
        }
        senseJoints(sensing, sense, q, qd);
        stepTorqueLoop(def, loop, tau, qd, sense.qdot, 1e-3);
      }
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << def.inner_rate << " Hz loop";
    EXPECT_TRUE(loop.tau_applied.allFinite());
  }
}

}  // namespace
}  // namespace pushsim::control
