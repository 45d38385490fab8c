#include "control/actuator/torque_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "control/actuator/torque_loop_presets.hpp"

namespace pushsim::control {
namespace {

// an open-loop actuator: the valve gets the desired torque (k_ff = 1), no feedback
TorqueLoopDef openLoopDef(int n, double time_constant, int delay_steps) {
  TorqueLoopGains g;
  g.kp = 0.0;
  g.ki = 0.0;
  g.kd = 0.0;
  g.k_ff = 1.0;
  g.k_vc = 0.0;
  g.bias = 0.0;
  HydraulicPlant p;
  p.time_constant = time_constant;
  p.piston_gain = 0.0;
  p.valve_offset = 0.0;
  TorqueLoopDef def = makeTorqueLoopDef(Eigen::VectorXd::Constant(n, 100.0), g, p);
  def.delay_steps = delay_steps;
  return def;
}

std::string errorOf(const TorqueLoopDef& def) {
  try {
    validateTorqueLoopDef(def);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TorqueLoop, IdealSourceAppliesTheSaturatedDesiredTorqueExactly) {
  Eigen::VectorXd limit(3);
  limit << 10.0, 50.0, 200.0;
  const TorqueLoopDef def = idealTorqueSourceDef(limit);
  TorqueLoopState s = makeTorqueLoopState(def);
  Eigen::VectorXd des(3);
  des << 3.25, -70.0, 199.5;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  stepTorqueLoop(def, s, des, zero, zero, 1e-3);
  EXPECT_EQ(s.tau_applied[0], 3.25);
  EXPECT_EQ(s.tau_applied[1], -50.0);
  EXPECT_EQ(s.tau_applied[2], 199.5);
  EXPECT_EQ(s.tau, s.tau_applied);
}

TEST(TorqueLoop, TransportDelayIsExactInInnerSteps) {
  for (int d : {0, 1, 3, 7}) {
    const TorqueLoopDef def = openLoopDef(1, 0.0, d);  // T_a = 0: the valve sets the torque
    TorqueLoopState s = makeTorqueLoopState(def);
    const double h = 1.0 / def.inner_rate;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    Eigen::VectorXd des(1);
    for (int k = 0; k < 20; ++k) {
      des[0] = k >= 5 ? 1.0 + k : 0.0;  // a distinct value every step from step 5 on
      stepTorqueLoop(def, s, des, zero, zero, h);
      const int src = k - d;
      const double expected = src >= 5 ? 1.0 + src : 0.0;
      EXPECT_DOUBLE_EQ(s.tau_applied[0], expected) << "delay " << d << " step " << k;
      EXPECT_EQ(s.tau[0], expected);
    }
  }
}

TEST(TorqueLoop, FirstOrderActuatorStepResponseIsExact) {
  const double ta = 0.005;
  const TorqueLoopDef def = openLoopDef(1, ta, 0);
  TorqueLoopState s = makeTorqueLoopState(def);
  const double h = 1.0 / def.inner_rate;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1), des = Eigen::VectorXd::Constant(1, 10.0);
  stepTorqueLoop(def, s, des, zero, zero, h);
  // average of 10 (1 - exp(-t/T_a)) over the first step
  EXPECT_NEAR(s.tau_applied[0], 10.0 * (1.0 - ta / h * (1.0 - std::exp(-h / ta))), 1e-12);
  for (int k = 2; k <= 100; ++k) {
    stepTorqueLoop(def, s, des, zero, zero, h);
    EXPECT_NEAR(s.tau[0], 10.0 * (1.0 - std::exp(-k * h / ta)), 1e-11) << k;
  }
  // one 1 ms call = 5 inner steps, same trajectory
  TorqueLoopState t = makeTorqueLoopState(def);
  stepTorqueLoop(def, t, des, zero, zero, 1e-3);
  EXPECT_EQ(t.inner_steps, 5);
  EXPECT_NEAR(t.tau[0], 10.0 * (1.0 - std::exp(-1e-3 / ta)), 1e-12);
  EXPECT_NEAR(t.tau_applied[0], 10.0 * (1.0 - ta / 1e-3 * (1.0 - std::exp(-1e-3 / ta))), 1e-12);
}

TEST(TorqueLoop, VelocityCompensationCancelsThePistonFlow) {
  // open loop with b = -beta: the steady torque is tau_des - k_p qd + k_vc qd_meas
  HydraulicPlant p;  // k_p = 15, beta = 2
  p.reference_effort = 100.0;  // the joint's own size: no scaling
  TorqueLoopGains g;
  g.kp = g.ki = g.kd = 0.0;
  g.k_ff = 1.0;
  g.bias = -p.valve_offset;
  for (double kvc : {0.0, p.piston_gain}) {
    g.k_vc = kvc;
    const TorqueLoopDef def = makeTorqueLoopDef(Eigen::VectorXd::Constant(1, 100.0), g, p);
    TorqueLoopState s = makeTorqueLoopState(def);
    const Eigen::VectorXd des = Eigen::VectorXd::Constant(1, 20.0);
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(1, 0.8);
    for (int k = 0; k < 1000; ++k) stepTorqueLoop(def, s, des, qd, qd, 1e-3);
    EXPECT_NEAR(s.tau[0], 20.0 - (p.piston_gain - kvc) * 0.8, 1e-9) << "k_vc " << kvc;
  }
}

TEST(TorqueLoop, ThePlantAndItsCompensationScaleWithTheActuatorSize) {
  HydraulicPlant p;  // k_p = 15, beta = 2 for a 150 N m actuator
  TorqueLoopGains g;
  g.k_vc = 15.0;
  g.bias = -2.0;
  Eigen::VectorXd limit(3);
  limit << 75.0, 150.0, 300.0;
  const TorqueLoopDef def = makeTorqueLoopDef(limit, g, p);
  for (int j = 0; j < 3; ++j) {
    const double s = limit[j] / 150.0;
    EXPECT_DOUBLE_EQ(def.piston_gain[j], 15.0 * s * s);  // a flow loss: area squared
    EXPECT_DOUBLE_EQ(def.k_vc[j], 15.0 * s * s);         // cancels it at every size
    EXPECT_DOUBLE_EQ(def.valve_offset[j], 2.0 * s);      // a pressure times the area
    EXPECT_DOUBLE_EQ(def.bias[j], -2.0 * s);
    EXPECT_DOUBLE_EQ(def.kp[j], g.kp);                   // the PID acts on torque: unscaled
  }
  p.reference_effort = 0.0;
  EXPECT_THROW(makeTorqueLoopDef(limit, g, p), std::invalid_argument);
}

TEST(TorqueLoop, PidTracksAConstantTorqueWithoutSteadyStateError) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(2, 150.0);
  for (TorqueLoopDef def : {eq21TorqueLoopDef(limit), eq22TorqueLoopDef(limit)}) {
    def.bias.setZero();       // the integral alone must remove the valve offset,
    def.k_vc.setZero();       // and the piston disturbance of a steady motion
    TorqueLoopState s = makeTorqueLoopState(def);
    Eigen::VectorXd des(2), qd(2);
    des << 42.0, -17.5;
    qd << 0.6, -1.1;
    for (int k = 0; k < 3000; ++k) stepTorqueLoop(def, s, des, qd, qd, 1e-3);
    EXPECT_NEAR(s.tau[0], 42.0, 1e-9) << def.inner_rate;
    EXPECT_NEAR(s.tau[1], -17.5, 1e-9);
    EXPECT_NEAR(s.tau_applied[0], 42.0, 1e-9);
  }
}

TEST(TorqueLoop, SaturationBoundsTheTorqueAndAntiWindupAvoidsOvershoot) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, 100.0);
  HydraulicPlant plant;
  plant.reference_effort = 100.0;  // k_p = 15 on this joint
  const TorqueLoopDef def = eq22TorqueLoopDef(limit, plant);
  TorqueLoopState s = makeTorqueLoopState(def);
  Eigen::VectorXd des = Eigen::VectorXd::Constant(1, 1e6), qd = Eigen::VectorXd::Zero(1);
  double peak = 0.0;
  for (int k = 0; k < 500; ++k) {
    stepTorqueLoop(def, s, des, qd, qd, 1e-3);
    peak = std::max(peak, std::abs(s.tau[0]));
    EXPECT_LE(std::abs(s.tau_applied[0]), 100.0);
  }
  EXPECT_LE(peak, 100.0);
  EXPECT_NEAR(s.tau[0], 100.0, 1e-9);  // it reaches the limit
  des[0] = -1e6;
  for (int k = 0; k < 500; ++k) stepTorqueLoop(def, s, des, qd, qd, 1e-3);
  EXPECT_NEAR(s.tau[0], -100.0, 1e-9);

  // a fast motion eats more flow than the open valve supplies: the valve saturates and
  // the torque falls short of 60 N m for 1 s; the frozen integral then lets it come back
  // without overshooting
  des[0] = 60.0;
  qd[0] = 30.0;  // k_p qd = 450 N m > valve limit 200 N m
  for (int k = 0; k < 1000; ++k) stepTorqueLoop(def, s, des, qd, qd, 1e-3);
  EXPECT_LT(s.tau[0], 0.0);
  qd[0] = 0.0;
  double overshoot = 0.0;
  for (int k = 0; k < 1000; ++k) {
    stepTorqueLoop(def, s, des, qd, qd, 1e-3);
    overshoot = std::max(overshoot, s.tau[0] - 60.0);
  }
  EXPECT_LT(overshoot, 0.05 * 60.0);
  EXPECT_NEAR(s.tau[0], 60.0, 1e-6);
}

TEST(TorqueLoop, DurationsThatAreNotWholeInnerStepsCarryOver) {
  const TorqueLoopDef def = eq22TorqueLoopDef(Eigen::VectorXd::Constant(1, 100.0));
  TorqueLoopState s = makeTorqueLoopState(def);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(1);
  for (int k = 0; k < 10; ++k) stepTorqueLoop(def, s, z, z, z, 0.3e-3);  // 3 ms
  EXPECT_EQ(s.inner_steps, 15);
  TorqueLoopState t = makeTorqueLoopState(def);
  for (int k = 0; k < 1000; ++k) stepTorqueLoop(def, t, z, z, z, 1e-3);
  EXPECT_EQ(t.inner_steps, 5000);
  // a step shorter than the inner period holds the current torque
  TorqueLoopState u = makeTorqueLoopState(def);
  stepTorqueLoop(def, u, Eigen::VectorXd::Constant(1, 5.0), z, z, 0.1e-3);
  EXPECT_EQ(u.inner_steps, 0);
  EXPECT_EQ(u.tau_applied[0], 0.0);
}

TEST(TorqueLoop, ResetHoldsTheGivenTorqueAtRest) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(2, 150.0);
  for (const TorqueLoopDef& def : {eq21TorqueLoopDef(limit), eq22TorqueLoopDef(limit)}) {
    TorqueLoopState s = makeTorqueLoopState(def);
    Eigen::VectorXd tau0(2);
    tau0 << 20.0, -35.0;
    resetTorqueLoop(def, s, tau0);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
    for (int k = 0; k < 200; ++k) {
      stepTorqueLoop(def, s, tau0, z, z, 1e-3);
      ASSERT_NEAR(s.tau_applied[0], 20.0, 1e-12) << k;
      ASSERT_NEAR(s.tau_applied[1], -35.0, 1e-12) << k;
    }
  }
}

TEST(TorqueLoop, NonFiniteDesiredTorqueIsZeroedAndCounted) {
  const TorqueLoopDef def = idealTorqueSourceDef(Eigen::VectorXd::Constant(2, 10.0));
  TorqueLoopState s = makeTorqueLoopState(def);
  Eigen::VectorXd des(2);
  des << std::numeric_limits<double>::quiet_NaN(), 4.0;
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
  stepTorqueLoop(def, s, des, z, z, 1e-3);
  EXPECT_EQ(s.nonfinite_inputs, 1);
  EXPECT_EQ(s.tau_applied[0], 0.0);
  EXPECT_EQ(s.tau_applied[1], 4.0);
}

TEST(TorqueLoop, ValidationNamesTheOffendingField) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(3, 100.0);
  TorqueLoopDef def = eq22TorqueLoopDef(limit);
  EXPECT_EQ(errorOf(def), "");
  def.kp.resize(2);
  EXPECT_NE(errorOf(def).find("TorqueLoopDef.kp"), std::string::npos) << errorOf(def);
  def = eq22TorqueLoopDef(limit);
  def.effort_limit[1] = 0.0;
  EXPECT_NE(errorOf(def).find("TorqueLoopDef.effort_limit[1]"), std::string::npos);
  def = eq22TorqueLoopDef(limit);
  def.time_constant[2] = -1e-3;
  EXPECT_NE(errorOf(def).find("TorqueLoopDef.time_constant[2]"), std::string::npos);
  def = eq22TorqueLoopDef(limit);
  def.ki[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf(def).find("TorqueLoopDef.ki[0]"), std::string::npos);
  def = eq22TorqueLoopDef(limit);
  def.inner_rate = 0.0;
  EXPECT_NE(errorOf(def).find("TorqueLoopDef.inner_rate"), std::string::npos);
  def = eq22TorqueLoopDef(limit);
  def.delay_steps = -1;
  EXPECT_NE(errorOf(def).find("TorqueLoopDef.delay_steps"), std::string::npos);
  def = eq22TorqueLoopDef(limit);
  def.valve_limit_ratio = 0.5;
  EXPECT_NE(errorOf(def).find("TorqueLoopDef.valve_limit_ratio"), std::string::npos);

  def = eq22TorqueLoopDef(limit);
  TorqueLoopState s = makeTorqueLoopState(def);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(stepTorqueLoop(def, s, z, z, z, 0.0), std::invalid_argument);
  EXPECT_THROW(stepTorqueLoop(def, s, Eigen::VectorXd::Zero(2), z, z, 1e-3), std::invalid_argument);
  EXPECT_THROW(resetTorqueLoop(def, s, Eigen::VectorXd::Zero(4)), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
