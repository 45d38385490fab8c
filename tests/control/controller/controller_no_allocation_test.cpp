// The per-tick step of the LQR controllers never touches the heap (Controller::step's
// contract).
// Its executable links tests/support/counting_allocator.cpp, which counts heap allocations.
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "control/controller/lqr_controller.hpp"
#include "control/controller/pd_diag_controller.hpp"
#include "control/model/configuration.hpp"
#include "tests/control/controller/lqr_test_support.hpp"
#include "tests/support/counting_allocator.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::control {
namespace {

using pushsim::testing::allocationsDuring;

TEST(ControllerNoAllocation, TheCounterSeesHeapAllocations) {
  EXPECT_GT(allocationsDuring([] { delete new std::vector<double>(100); }), 0);
#if PUSHSIM_COUNT_MALLOC
  EXPECT_GT(allocationsDuring([] { Eigen::VectorXd x(50); x.setZero(); }), 0);
#endif
}

TEST(ControllerNoAllocation, LqrAndPdDiagStepsDoNotAllocate) {
  for (const char* which : {"stand", "sagittal"}) {
    const engine::Scenario& s = testing::shippedScenario(which);
    const Model& model = *s.model;
    const ControllerContext ctx = testing::contextOf(s);
    std::vector<std::unique_ptr<Controller>> controllers;
    controllers.push_back(std::make_unique<LqrController>(ctx, LqrCost::Momentum, s.controller.params));
    controllers.push_back(std::make_unique<LqrController>(
        ctx, LqrCost::Plain, defaultParams(lqrParamSpecs(LqrCost::Plain), model.nj)));
    controllers.push_back(std::make_unique<PdDiagController>(ctx, s.controller.params));
    Sensors sensors;
    sensors.q = s.q0;
    sensors.q[7 + 3] += 0.02;
    sensors.v = Eigen::VectorXd::Constant(model.nv, 0.01);
    Command cmd;
    cmd.tau.resize(model.nj);
    for (auto& c : controllers) {
      c->step(sensors, cmd);  // warm-up outside the count
      const long n = allocationsDuring([&] {
        for (int k = 0; k < 100; ++k) {
          sensors.t = 1.0 + 0.001 * k;
          c->step(sensors, cmd);
        }
      });
      EXPECT_EQ(n, 0) << c->type() << " on " << which;
      EXPECT_TRUE(cmd.tau.allFinite());
    }
  }
}

// a state far enough from the posture that the contact wrench guard has to correct the torques
// (its QP path), in double support
TEST(ControllerNoAllocation, TheContactWrenchGuardCorrectsWithoutAllocating) {
  const engine::Scenario& s = testing::shippedScenario("stand");
  const Model& model = *s.model;
  LqrController c(testing::contextOf(s), LqrCost::Momentum, s.controller.params);
  const auto& names = c.telemetry().names;
  const auto it = std::find(names.begin(), names.end(), "wrench_guard");
  ASSERT_NE(it, names.end());
  const auto signal = it - names.begin();
  Sensors sensors;
  sensors.q = s.q0;
  sensors.q[1] += 0.08;  // base 8 cm to the left of the posture
  sensors.v = Eigen::VectorXd::Zero(model.nv);
  sensors.v[3] = 2.0;    // rolling [rad/s]
  Command cmd;
  cmd.tau.resize(model.nj);
  c.step(sensors, cmd);
  ASSERT_EQ(c.telemetry().values[signal], static_cast<double>(WrenchGuardOutcome::Corrected));
  int corrected = 0;
  const long n = allocationsDuring([&] {
    for (int k = 0; k < 100; ++k) {
      sensors.t = 1.0 + 0.001 * k;
      c.step(sensors, cmd);
      corrected += c.telemetry().values[signal] == static_cast<double>(WrenchGuardOutcome::Corrected);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(corrected, 100);
  EXPECT_TRUE(cmd.tau.allFinite());
}

// one-foot recovery through every phase and both blends: pushed out (lateral DCM past
// lift_dcm), held on the left foot, lowering, touchdown, shifting back, double support
TEST(ControllerNoAllocation, OneFootRecoveryPhasesDoNotAllocate) {
  const engine::Scenario s =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_double_support.yaml"));
  const Model& model = *s.model;
  ParamValues params = s.controller.params;
  params.at("one_foot_recovery")[0] = 1.0;
  LqrController c(testing::contextOf(s), LqrCost::Momentum, params);
  ASSERT_NE(c.oneFootRecovery(), nullptr);
  Sensors sensors;
  sensors.q = s.q0;
  sensors.v = Eigen::VectorXd::Zero(model.nv);
  sensors.left_foot_normal_force = 300.0;
  sensors.right_foot_normal_force = 300.0;
  Command cmd;
  cmd.tau.resize(model.nj);
  c.step(sensors, cmd);  // warm-up outside the count
  std::vector<SupportPhase> seen;
  seen.reserve(4000);
  const long n = allocationsDuring([&] {
    for (int k = 0; k < 3000; ++k) {
      const double t = 1.0 + 0.001 * k;
      sensors.t = t;
      // 0-0.1 s: moving left at 0.5 m/s; then standing over the one-foot posture's CoM; the
      // right foot feels the ground from 0.5 s on
      sensors.q = t < 1.1 ? s.q0 : c.oneFootRecovery()->laws[0].q_down;
      sensors.v.setZero();
      if (t < 1.1) sensors.v[1] = 0.5;
      sensors.right_foot_normal_force = t < 1.5 ? 0.0 : 100.0;
      c.step(sensors, cmd);
      if (seen.empty() || seen.back() != c.supportState().phase) seen.push_back(c.supportState().phase);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(cmd.tau.allFinite());
  const std::vector<SupportPhase> want = {SupportPhase::OneFoot, SupportPhase::Lowering,
                                          SupportPhase::Recentering, SupportPhase::Double};
  EXPECT_EQ(seen, want);
}

}  // namespace
}  // namespace pushsim::control
