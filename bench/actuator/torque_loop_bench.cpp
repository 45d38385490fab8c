// One 1 kHz control tick of the actuator model for the 31-joint humanoid: sensing (noise,
// finite-difference velocity, two Butterworth filters) then the torque loop advanced by
// 1 ms (5 inner PID + plant steps for eq. 2.2, 1 for eq. 2.1). Run: build/bench/actuator/actuator_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"
#include "control/actuator/torque_loop_presets.hpp"

namespace pushsim::control {
namespace {

constexpr int kJoints = 31;
constexpr double kTick = 1e-3;  // [s]

enum class Loop { Eq21, Eq22, Ideal };

TorqueLoopDef loopDef(Loop loop) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(kJoints, 150.0);
  switch (loop) {
    case Loop::Eq21:
      return eq21TorqueLoopDef(limit);
    case Loop::Eq22:
      return eq22TorqueLoopDef(limit);
    case Loop::Ideal:
      break;
  }
  return idealTorqueSourceDef(limit);
}

void controlTick(benchmark::State& state, Loop loop) {
  const TorqueLoopDef def = loopDef(loop);
  const JointSensingDef sensing;  // robot-like: noise, finite differences, 25 Hz filters
  TorqueLoopState loop_state = makeTorqueLoopState(def);
  JointSensingState sense = makeJointSensingState(sensing, kJoints);
  Eigen::VectorXd q(kJoints), qd(kJoints), tau_des(kJoints);
  long tick = 0;
  for (auto _ : state) {
    // a moving state and command, so nothing is constant across iterations
    const double t = static_cast<double>(tick++) * kTick;
    for (int i = 0; i < kJoints; ++i) {
      q[i] = 0.3 * std::sin(6.0 * t + i);
      qd[i] = 1.8 * std::cos(6.0 * t + i);
      tau_des[i] = 40.0 * std::sin(31.0 * t + 0.5 * i);
    }
    senseJoints(sensing, sense, q, qd);
    stepTorqueLoop(def, loop_state, tau_des, qd, sense.qdot, kTick);
    benchmark::DoNotOptimize(loop_state.tau_applied.data());
    benchmark::ClobberMemory();
  }
  state.counters["joints"] = kJoints;
  state.counters["inner_steps_per_tick"] =
      static_cast<double>(loop_state.inner_steps) / static_cast<double>(tick);
}

void BM_ControlTick_Eq22_31Joints(benchmark::State& state) { controlTick(state, Loop::Eq22); }
void BM_ControlTick_Eq21_31Joints(benchmark::State& state) { controlTick(state, Loop::Eq21); }
void BM_ControlTick_Ideal_31Joints(benchmark::State& state) { controlTick(state, Loop::Ideal); }

// the inputs' sin/cos alone, to subtract from the figures above
void BM_InputGeneration_31Joints(benchmark::State& state) {
  Eigen::VectorXd q(kJoints), qd(kJoints), tau_des(kJoints);
  long tick = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(tick++) * kTick;
    for (int i = 0; i < kJoints; ++i) {
      q[i] = 0.3 * std::sin(6.0 * t + i);
      qd[i] = 1.8 * std::cos(6.0 * t + i);
      tau_des[i] = 40.0 * std::sin(31.0 * t + 0.5 * i);
    }
    benchmark::DoNotOptimize(q.data());
    benchmark::DoNotOptimize(qd.data());
    benchmark::DoNotOptimize(tau_des.data());
    benchmark::ClobberMemory();
  }
}

BENCHMARK(BM_ControlTick_Eq22_31Joints);
BENCHMARK(BM_ControlTick_Eq21_31Joints);
BENCHMARK(BM_ControlTick_Ideal_31Joints);
BENCHMARK(BM_InputGeneration_31Joints);

}  // namespace
}  // namespace pushsim::control

BENCHMARK_MAIN();
