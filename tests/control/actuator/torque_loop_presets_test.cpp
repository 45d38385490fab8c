#include "control/actuator/torque_loop_presets.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pushsim::control {
namespace {

TEST(TorqueLoopPresets, FollowTheCrossoverRuleAndTheThesisStructure) {
  HydraulicPlant plant;
  plant.time_constant = 0.004;
  plant.piston_gain = 9.0;
  plant.valve_offset = -1.5;
  plant.reference_effort = 80.0;  // the joints' own size: k_vc and bias are the plant's
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(4, 80.0);

  const TorqueLoopDef old_loop = eq21TorqueLoopDef(limit, plant);
  EXPECT_EQ(old_loop.source, TorqueSource::Hydraulic);
  EXPECT_EQ(old_loop.inner_rate, 1000.0);
  EXPECT_EQ(old_loop.delay_steps, 2);
  // PI zero on the actuator pole: ki / kp = 1 / T_a, crossover kp / T_a
  EXPECT_DOUBLE_EQ(old_loop.kp[3], kEq21Crossover * 0.004);
  EXPECT_DOUBLE_EQ(old_loop.ki[3] / old_loop.kp[3], 1.0 / 0.004);
  EXPECT_EQ(old_loop.k_vc[0], 9.0);  // eq. 2.1 compensates the piston
  EXPECT_EQ(old_loop.bias[0], 1.5);

  const TorqueLoopDef new_loop = eq22TorqueLoopDef(limit, plant);
  EXPECT_EQ(new_loop.inner_rate, 5000.0);
  EXPECT_EQ(new_loop.delay_steps, 1);
  EXPECT_DOUBLE_EQ(new_loop.kp[0], kEq22Crossover * 0.004);
  EXPECT_EQ(new_loop.k_vc[0], 0.0);  // eq. 2.2 has no velocity term
  EXPECT_EQ(new_loop.bias[2], 1.5);
  EXPECT_EQ(new_loop.time_constant[1], 0.004);

  EXPECT_EQ(idealTorqueSourceDef(limit).source, TorqueSource::Ideal);
}

TEST(TorqueLoopPresets, DefaultGainsAreTheNewLoopForTheDefaultPlant) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, 80.0);
  const TorqueLoopDef uniform = makeTorqueLoopDef(limit);
  const TorqueLoopDef preset = eq22TorqueLoopDef(limit);
  EXPECT_DOUBLE_EQ(uniform.kp[0], preset.kp[0]);
  EXPECT_DOUBLE_EQ(uniform.ki[0], preset.ki[0]);
  EXPECT_DOUBLE_EQ(uniform.bias[0], preset.bias[0]);
  EXPECT_EQ(uniform.inner_rate, preset.inner_rate);
  EXPECT_EQ(uniform.delay_steps, preset.delay_steps);
}

TEST(TorqueLoopPresets, RejectBadLimitsAndPlants) {
  EXPECT_THROW(eq21TorqueLoopDef(Eigen::VectorXd::Constant(2, -1.0)), std::invalid_argument);
  HydraulicPlant plant;
  plant.time_constant = 0.0;
  EXPECT_THROW(eq22TorqueLoopDef(Eigen::VectorXd::Constant(2, 10.0), plant), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
