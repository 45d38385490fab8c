// The sampled closed-loop checks: the plain one against a scalar closed form, and the ones
// through the joint sensing chain and the torque loop against a step-by-step simulation that
// runs the real sensing code (senseJoints) and torque loop (stepTorqueLoop) on the same
// discretized plant.
#include "control/lqr/sampled_closed_loop.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/actuator/torque_loop_presets.hpp"

namespace pushsim::control {
namespace {

TEST(SampledClosedLoop, ScalarSystemMatchesItsClosedForm) {
  const double a = 3.0, b = 2.0, k = 5.0, dt = 0.01;
  const double phi = std::exp(a * dt);
  const double gamma = (phi - 1.0) / a * b;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, a);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Constant(1, 1, b);
  Eigen::MatrixXd K = Eigen::MatrixXd::Constant(1, 1, k);
  EXPECT_NEAR(sampledDominantMode(A, B, K, dt).spectral_radius, std::abs(phi - gamma * k), 1e-12);
  EXPECT_EQ(sampledDominantMode(A, B, K, dt).frequency, 0.0);  // a real pole
  // a gain that is stabilizing in continuous time (a - b k < 0) but too high for the period
  K(0, 0) = 150.0;
  const SampledLoopMode fast = sampledDominantMode(A, B, K, dt);
  EXPECT_GT(fast.spectral_radius, 1.0);
  EXPECT_NEAR(fast.frequency, 0.5 / dt, 1e-9);  // a negative real pole alternates: Nyquist
}

struct Plant {
  int nv = 4, nj = 2, n = 6;  // a 2-dof "base", 2 joints; reduced to 6 of the 8 states
  Eigen::MatrixXd A, B, K_m, N, Phi, Gamma;
  double dt = 1e-3;

  Plant() {
    std::srand(7);
    A = Eigen::MatrixXd::Random(n, n) * 20.0;
    B = Eigen::MatrixXd::Random(n, nj) * 10.0;
    K_m = Eigen::MatrixXd::Random(nj, n) * 3.0;
    const Eigen::MatrixXd R = Eigen::MatrixXd::Random(2 * nv, n);
    N = Eigen::HouseholderQR<Eigen::MatrixXd>(R).householderQ() * Eigen::MatrixXd::Identity(2 * nv, n);
    // zero-order hold by its closed form (A is invertible here), not the block exponential
    // the implementation uses: Gamma = A^-1 (Phi - I) B
    Phi = (A * dt).exp();
    Gamma = A.fullPivLu().solve((Phi - Eigen::MatrixXd::Identity(n, n)) * B);
  }
};

// the reduced state after `steps` samples of the loop that reads the joints through
// senseJoints; the first sample (which initialises the filters) is taken at rest. With a
// `loop`, the law's torque is its desired torque and the plant gets its tick average; the
// loop reads the true joint rate (piston) and the sensed one (k_vc), as SimLoop::tick does.
Eigen::VectorXd simulate(const Plant& p, const JointSensingDef& def, const TorqueLoopDef* loop,
                         const Eigen::VectorXd& x0, int steps) {
  JointSensingState sensing = makeJointSensingState(def, p.nj);
  senseJoints(def, sensing, Eigen::VectorXd::Zero(p.nj), Eigen::VectorXd::Zero(p.nj));
  TorqueLoopState torque;
  if (loop != nullptr) torque = makeTorqueLoopState(*loop);
  const Eigen::MatrixXd K = p.K_m * p.N.transpose();
  const int base = p.nv - p.nj;
  Eigen::VectorXd x = x0;
  for (int k = 0; k < steps; ++k) {
    Eigen::VectorXd full = p.N * x;
    const Eigen::VectorXd qd_true = full.segment(p.nv + base, p.nj);
    senseJoints(def, sensing, full.segment(base, p.nj), qd_true);
    full.segment(base, p.nj) = sensing.q;
    full.segment(p.nv + base, p.nj) = sensing.qdot;
    const Eigen::VectorXd u = -K * full;
    if (loop == nullptr) {
      x = p.Phi * x + p.Gamma * u;
    } else {
      stepTorqueLoop(*loop, torque, u, qd_true, sensing.qdot, p.dt);
      x = p.Phi * x + p.Gamma * torque.tau_applied;
    }
  }
  return x;
}

// M of the check against the simulation above, from the same start, over 1 ... 40 samples
void expectMatchesSimulation(const JointSensingDef& def, const TorqueLoopDef* loop = nullptr,
                             int loop_states = 0) {
  const Plant p;
  const Eigen::MatrixXd K = p.K_m * p.N.transpose();
  const Eigen::MatrixXd M =
      loop == nullptr ? sampledClosedLoopWithSensing(p.A, p.B, K, p.N, p.dt, def)
                      : sampledClosedLoopThroughActuation(p.A, p.B, K, p.N, p.dt, def, *loop);
  ASSERT_EQ(M.rows(), p.n + 5 * p.nj + loop_states * p.nj);
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(p.n, -1.0, 1.0);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(M.rows());
  z.head(p.n) = x0;
  for (const int steps : {1, 2, 5, 40}) {
    Eigen::VectorXd zk = z;
    for (int k = 0; k < steps; ++k) zk = M * zk;
    const Eigen::VectorXd x = simulate(p, def, loop, x0, steps);
    EXPECT_LT((zk.head(p.n) - x).norm(), 1e-9 * (1.0 + x.norm()))
        << steps << " steps" << (loop != nullptr ? " through a torque loop" : "");
  }
}

TEST(SampledClosedLoop, ThroughFilteredFiniteDifferencesMatchesTheSensingCode) {
  JointSensingDef def;  // the robot's: finite differences, both filters at 25 Hz
  def.position_noise_std = 0.0;
  expectMatchesSimulation(def);
  def.cutoff = 80.0;
  def.filter_position = false;
  expectMatchesSimulation(def);
  def.velocity_source = VelocitySource::Measured;
  def.filter_position = true;
  expectMatchesSimulation(def);
}

// the linear part of a loop: no offsets (its limits are set far away)
TorqueLoopDef linearLoop(TorqueLoopDef loop) {
  loop.bias.setZero();
  loop.valve_offset.setZero();
  return loop;
}

TEST(SampledClosedLoop, ThroughTheTorqueLoopMatchesTheLoopCode) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(2, 1e12);  // never saturates
  HydraulicPlant plant;
  plant.reference_effort = 1e12;  // k_p = 15, the plant of the presets unscaled
  JointSensingDef robot;         // finite differences, both filters at 25 Hz
  robot.position_noise_std = 0.0;
  // eq. 2.2: 5 inner steps per tick, one step of delay -> tau, integral, tau_prev, delay
  const TorqueLoopDef new_loop = linearLoop(eq22TorqueLoopDef(limit, plant));
  expectMatchesSimulation(robot, &new_loop, 4);
  // eq. 2.1: k_vc on the sensed velocity, two steps of delay, 1 kHz inner loop
  const TorqueLoopDef old_loop = linearLoop(eq21TorqueLoopDef(limit, plant));
  expectMatchesSimulation(robot, &old_loop, 5);
  expectMatchesSimulation(idealJointSensingDef(), &old_loop, 5);
  // an ideal source adds nothing to the sensing loop
  const Eigen::MatrixXd K = Plant().K_m * Plant().N.transpose();
  const Plant p;
  EXPECT_EQ((sampledClosedLoopThroughActuation(p.A, p.B, K, p.N, p.dt, robot,
                                               idealTorqueSourceDef(limit)) -
             sampledClosedLoopWithSensing(p.A, p.B, K, p.N, p.dt, robot))
                .norm(),
            0.0);
  // a loop for another number of joints is refused
  EXPECT_THROW(sampledClosedLoopThroughActuation(p.A, p.B, K, p.N, p.dt, robot,
                                                 eq22TorqueLoopDef(Eigen::VectorXd::Constant(3, 1e3))),
               std::invalid_argument);
}

TEST(SampledClosedLoop, TrueStateSensingGivesThePlainRadius) {
  const Plant p;
  const JointSensingDef ideal = idealJointSensingDef();
  EXPECT_TRUE(passesTrueJointState(ideal));
  EXPECT_FALSE(passesTrueJointState(JointSensingDef{}));
  const SampledLoopMode with = sampledDominantModeWithSensing(p.A, p.B, p.K_m * p.N.transpose(), p.N, p.dt, ideal);
  const SampledLoopMode plain = sampledDominantMode(p.A, p.B, p.K_m, p.dt);
  EXPECT_NEAR(with.spectral_radius, plain.spectral_radius, 1e-9);
  EXPECT_NEAR(with.frequency, plain.frequency, 1e-6);
}

TEST(SampledClosedLoop, RejectsInconsistentSizes) {
  const Plant p;
  EXPECT_THROW(sampledClosedLoopWithSensing(p.A, p.B, p.K_m * p.N.transpose(), p.N.topRows(6), p.dt, JointSensingDef{}),
               std::invalid_argument);
  EXPECT_THROW(sampledClosedLoopWithSensing(p.A, p.B, p.K_m * p.N.transpose(), p.N, 0.0, JointSensingDef{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
