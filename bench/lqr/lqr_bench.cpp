// Speed of the LQR stack on one core, for the 31-joint humanoid (nv = 37).
// Goals (issue 5): linearization + CARE for double support <= 30 ms (the GUI recomputes gains
// while a slider moves); the per-tick law <= 10 us; the whole headless stack (physics, torque
// loop, LQR) >= 4x real time.
// Run: build/bench/lqr/lqr_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "app/runner/headless_run.hpp"
#include "control/actuator/torque_loop_presets.hpp"
#include "control/controller/controller_registry.hpp"
#include "control/controller/lqr_controller.hpp"
#include "control/lqr/care.hpp"
#include "control/lqr/lqr_law.hpp"
#include "engine/scenario/controller_context.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim {
namespace {

const engine::Scenario& scenario(const std::string& name) {
  static const engine::Scenario stand =
      engine::loadScenario(std::string(PUSHSIM_SOURCE_DIR) + "/scenarios/lqr_stand.yaml");
  static const engine::Scenario one_foot =
      engine::loadScenario(std::string(PUSHSIM_SOURCE_DIR) + "/scenarios/single_support_push.yaml");
  // the second robot (issue 17): 32 joints with the fingers locked, nv = 38
  static const engine::Scenario jvrc1 =
      engine::loadScenario(std::string(PUSHSIM_SOURCE_DIR) + "/scenarios/jvrc1_lqr_push.yaml");
  return name == "double" ? stand : name == "jvrc1" ? jvrc1 : one_foot;
}

control::ParamValues momentumParams(const engine::Scenario& s) {
  // the scenario's tuning if it is an lqr_momentum scenario, else the defaults
  if (s.controller.type == "lqr_momentum") return s.controller.params;
  return control::defaultParams(control::lqrParamSpecs(control::LqrCost::Momentum), s.model->nj);
}

// the whole design as the GUI worker runs it: gravity compensation, linearization (74
// contact-dynamics evaluations), null-space reduction, cost, CARE, sampled-loop check
void BM_LqrDesign(benchmark::State& state, const std::string& support) {
  const engine::Scenario& s = scenario(support);
  const control::ControllerContext ctx = engine::controllerContext(s);
  const control::ParamValues params = momentumParams(s);
  double residual = 0.0, states = 0.0;
  for (auto _ : state) {
    const auto gains = control::computeLqrGains(ctx, control::LqrCost::Momentum, params);
    residual = gains->care.residual;
    states = static_cast<double>(gains->linearization.A_m.rows());
    benchmark::DoNotOptimize(gains->K.data());
  }
  state.counters["care_residual"] = residual;
  state.counters["reduced_states"] = states;
}
BENCHMARK_CAPTURE(BM_LqrDesign, double_support, std::string("double"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LqrDesign, single_support, std::string("single"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LqrDesign, jvrc1_double_support, std::string("jvrc1"))->Unit(benchmark::kMillisecond);

// the double-support design checked through the robot's joint sensing (filters and finite
// differences in the sampled loop), with an R_acc it passes: /0 the sensing alone (205 states
// instead of 50); /1 the eq. 2.2 torque loop as well (329 states), as for
// scenarios/lqr_push_robot_actuation.yaml
void BM_LqrDesignRobotSensing(benchmark::State& state) {
  const engine::Scenario& s = scenario("double");
  control::ControllerContext ctx = engine::controllerContext(s);
  ctx.joint_sensing = control::JointSensingDef{};  // the robot's defaults
  if (state.range(0) == 1) ctx.torque_loop = control::eq22TorqueLoopDef(s.model->effortLimits());
  control::ParamValues params = momentumParams(s);
  params["R_acc"].setConstant(2e-4);
  double radius = 0.0;
  for (auto _ : state) {
    const auto gains = control::computeLqrGains(ctx, control::LqrCost::Momentum, params);
    radius = gains->sampled_spectral_radius;
    benchmark::DoNotOptimize(gains->K.data());
  }
  state.counters["sampled_radius"] = radius;
}
BENCHMARK(BM_LqrDesignRobotSensing)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// the pieces of the double-support design
void BM_Linearization(benchmark::State& state) {
  const engine::Scenario& s = scenario("double");
  const control::ControllerContext ctx = engine::controllerContext(s);
  const control::LqrProblem p =
      control::lqrProblemFromParams(ctx, control::LqrCost::Momentum, momentumParams(s));
  const control::ContactSet set = control::makeContactSet(*s.model, p.contacts);
  const auto gains = control::computeLqrGains(ctx, control::LqrCost::Momentum, momentumParams(s));
  for (auto _ : state) {
    const control::ContactLinearization lin =
        control::linearizeContactDynamics(*s.model, set, p.q0, gains->tau0, p.linearization);
    benchmark::DoNotOptimize(lin.A_m.data());
  }
}
BENCHMARK(BM_Linearization)->Unit(benchmark::kMillisecond);

void BM_Care(benchmark::State& state) {
  const engine::Scenario& s = scenario("double");
  const auto g = control::computeLqrGains(engine::controllerContext(s), control::LqrCost::Momentum, momentumParams(s));
  int sign = 0, newton = 0;
  for (auto _ : state) {
    const control::CareResult r = control::solveCare(g->linearization.A_m, g->linearization.B_m, g->Q_m, g->R);
    sign = r.sign_iterations;
    newton = r.newton_iterations;
    benchmark::DoNotOptimize(r.K.data());
  }
  state.counters["sign_iterations"] = sign;
  state.counters["newton_iterations"] = newton;
}
BENCHMARK(BM_Care)->Unit(benchmark::kMillisecond);

// the per-tick law tau = tau0 - K [q [-] q_ref; v - v_ref], and the controller's whole step
void BM_LqrLaw(benchmark::State& state) {
  const engine::Scenario& s = scenario("double");
  const control::Model& m = *s.model;
  const auto g = control::computeLqrGains(engine::controllerContext(s), control::LqrCost::Momentum, momentumParams(s));
  control::LqrLawWorkspace ws(m);
  Eigen::VectorXd q = s.q0, v = Eigen::VectorXd::Constant(m.nv, 0.01), tau(m.nj);
  q[7] += 0.01;
  const Eigen::VectorXd v_ref = Eigen::VectorXd::Zero(m.nv);
  for (auto _ : state) {
    control::lqrLaw(m, g->K, g->tau0, s.q0, v_ref, q, v, ws, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_LqrLaw)->Unit(benchmark::kMicrosecond);

// arg 0: a state near the posture, where the contact wrench guard only checks its rows (one
// contact-dynamics solve); arg 1: a state where it has to correct the torques (its QP)
void BM_LqrControllerStep(benchmark::State& state) {
  const engine::Scenario& s = scenario("double");
  const control::Model& m = *s.model;
  control::LqrController c(engine::controllerContext(s), control::LqrCost::Momentum, momentumParams(s));
  control::Sensors sensors;
  sensors.q = s.q0;
  sensors.v = Eigen::VectorXd::Constant(m.nv, 0.01);
  if (state.range(0) == 1) {
    sensors.q[1] += 0.08;  // base 8 cm to the left
    sensors.v.setZero();
    sensors.v[3] = 2.0;    // rolling [rad/s]
  }
  control::Command cmd;
  cmd.tau.resize(m.nj);
  for (auto _ : state) {
    c.step(sensors, cmd);
    benchmark::DoNotOptimize(cmd.tau.data());
  }
}
BENCHMARK(BM_LqrControllerStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// one-foot recovery on (lqr_push_double_support.yaml): arg 0 in double support near the
// posture (the lateral DCM every tick on top of BM_LqrControllerStep/0); arg 1 on the left
// foot after a sideways push; arg 2 while a switch blends two laws (both computed)
void BM_LqrControllerStepOneFootRecovery(benchmark::State& state) {
  static const engine::Scenario s = engine::loadScenario(std::string(PUSHSIM_SOURCE_DIR) +
                                                         "/scenarios/lqr_push_double_support.yaml");
  const control::Model& m = *s.model;
  control::LqrController c(engine::controllerContext(s), control::LqrCost::Momentum, s.controller.params);
  control::Sensors sensors;
  sensors.q = s.q0;
  sensors.v = Eigen::VectorXd::Constant(m.nv, 0.01);
  sensors.left_foot_normal_force = sensors.right_foot_normal_force = 300.0;
  if (state.range(0) >= 1) {
    sensors.v.setZero();
    sensors.v[1] = 0.5;  // moving left: the lateral DCM is 0.14 m out
    sensors.right_foot_normal_force = 0.0;
  }
  control::Command cmd;
  cmd.tau.resize(m.nj);
  c.step(sensors, cmd);
  const bool advance = state.range(0) != 2;
  for (auto _ : state) {
    if (advance) sensors.t += 1e-3;
    c.step(sensors, cmd);
    benchmark::DoNotOptimize(cmd.tau.data());
  }
  state.counters["one_foot"] = control::onOneFoot(c.supportState().phase) ? 1 : 0;
}
BENCHMARK(BM_LqrControllerStepOneFootRecovery)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// the one-foot recovery's design as prepareParams runs it on top of the double-support
// design: two weight-shift postures (IK) and two one-foot LQR designs
void BM_OneFootRecoveryDesign(benchmark::State& state) {
  static const engine::Scenario s = engine::loadScenario(std::string(PUSHSIM_SOURCE_DIR) +
                                                         "/scenarios/lqr_push_double_support.yaml");
  const control::ControllerContext ctx = engine::controllerContext(s);
  for (auto _ : state) {
    auto r = control::makeOneFootRecovery(ctx, control::LqrCost::Momentum, s.controller.params);
    benchmark::DoNotOptimize(r.get());
  }
}
BENCHMARK(BM_OneFootRecoveryDesign)->Unit(benchmark::kMillisecond);

// whole headless runs (Bullet, sensing, torque loop, LQR, no log), as a real-time factor:
// arg 0 the ideal torque source, arg 1 the 5 kHz eq. 2.2 torque loop (joint sensing ideal:
// the default gains are not stable through the robot's sensing filters, docs/lqr.md)
void BM_HeadlessLqrStack(benchmark::State& state) {
  engine::Scenario s = scenario("double");
  s.duration = 5.0;
  s.output.log = false;
  if (state.range(0) == 1) {
    s.actuation.torque_loop = control::eq22TorqueLoopDef(s.model->effortLimits(), control::HydraulicPlant{});
  }
  double rtf = 0.0;
  for (auto _ : state) {
    app::SimLoop loop(s);
    const app::RunResult r = app::runHeadless(loop, app::RunOptions{});
    rtf = r.real_time_factor;
    benchmark::DoNotOptimize(r.sim_time);
  }
  state.counters["real_time_factor"] = rtf;
}
BENCHMARK(BM_HeadlessLqrStack)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace pushsim

BENCHMARK_MAIN();
