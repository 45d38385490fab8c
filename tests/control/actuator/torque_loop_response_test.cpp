#include "control/actuator/torque_loop_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "control/actuator/torque_loop_presets.hpp"

namespace pushsim::control {
namespace {

using cd = std::complex<double>;

// The scalar transfer function of a locked joint's loop, derived by hand in the z-domain
// of the inner rate (z = e^{j w h}):
//   plant  P = (1 - a) z^-(1 + d) / (1 - a z^-1),  a = exp(-h / T_a)
//   PI     C = kp + ki h / (1 - z^-1),  derivative on the torque Dd = kd (1 - z^-1) / h
//   U = (k_ff + C) R - (C + Dd) Y   =>   T = P (k_ff + C) / (1 + P (C + Dd))
//   the exact average of the continuous torque over an inner step, from tau and
//   target = (z - a) Y / (1 - a):  Mm = (hw (z - a) / (1 - a) + (h - hw)) / h
// The control tick holds R over N inner steps and averages the torque over them. Up- and
// down-sampling by N fold the inner response onto the tick rate, with Box = sum z^-m:
//   H(Omega) = 1/N^2 sum_{l<N} |Box(w_l)|^2 Mm(w_l) T(w_l),   w_l = (Omega + 2 pi l) / N
cd scalarLockedResponse(const TorqueLoopDef& def, int i, double control_rate, double f) {
  const double h = 1.0 / def.inner_rate;
  const int n = static_cast<int>(std::lround(def.inner_rate / control_rate));
  const double ta = def.time_constant[i];
  const double a = std::exp(-h / ta);
  const double hw = h - ta * (1.0 - a);
  const double omega = 2.0 * std::numbers::pi * f / control_rate;
  cd sum = 0.0;
  for (int l = 0; l < n; ++l) {
    const double w = (omega + 2.0 * std::numbers::pi * l) / n;
    const cd z = std::polar(1.0, w), zi = 1.0 / z;
    const cd p = (1.0 - a) * std::pow(zi, 1 + def.delay_steps) / (1.0 - a * zi);
    const cd c = def.kp[i] + def.ki[i] * h / (1.0 - zi);
    const cd dd = def.kd[i] * (1.0 - zi) / h;
    const cd t = p * (def.k_ff[i] + c) / (1.0 + p * (c + dd));
    const cd mm = (hw * (z - a) / (1.0 - a) + (h - hw)) / h;
    cd box = 0.0;
    for (int m = 0; m < n; ++m) box += std::pow(zi, m);
    sum += std::norm(box) * mm * t;
  }
  return sum / static_cast<double>(n * n);
}

TEST(TorqueLoopResponse, LockedJointMatchesTheScalarTransferFunction) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(2, 150.0);
  TorqueLoopDef custom = eq22TorqueLoopDef(limit);  // every term of the PID, longer delay
  custom.kd[1] = 2e-4;
  custom.k_ff[1] = 0.3;
  custom.delay_steps = 3;
  custom.time_constant[1] = 0.008;
  JointSensingDef sensing;
  JointLoad locked;
  locked.locked = true;
  for (const auto& [def, joint] : {std::pair{eq21TorqueLoopDef(limit), 0},
                                   std::pair{eq22TorqueLoopDef(limit), 1}, std::pair{custom, 1}}) {
    const LiftedTorqueLoop lifted = liftTorqueLoop(def, joint, sensing, locked);
    for (double f : {0.5, 5.0, 37.0, 120.0, 333.0, 480.0}) {
      const cd lifted_h = torqueLoopResponse(lifted, f);
      const cd scalar_h = scalarLockedResponse(def, joint, sensing.rate, f);
      EXPECT_NEAR(std::abs(lifted_h - scalar_h), 0.0, 1e-10)
          << def.inner_rate << " Hz loop at " << f << " Hz: " << lifted_h << " vs " << scalar_h;
    }
  }
}

TEST(TorqueLoopResponse, UnitDcGainFromTheIntegralAndUnityForTheIdealSource) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, 150.0);
  const JointSensingDef sensing;
  for (bool locked : {true, false}) {
    JointLoad load;
    load.locked = locked;
    for (const TorqueLoopDef& def : {eq21TorqueLoopDef(limit), eq22TorqueLoopDef(limit)}) {
      const cd h0 = torqueLoopResponse(liftTorqueLoop(def, 0, sensing, load), 0.0);
      EXPECT_NEAR(h0.real(), 1.0, 1e-9);
      EXPECT_NEAR(h0.imag(), 0.0, 1e-9);
    }
  }
  const LiftedTorqueLoop ideal = liftTorqueLoop(idealTorqueSourceDef(limit), 0, sensing, JointLoad{});
  EXPECT_EQ(torqueLoopResponse(ideal, 17.0), cd(1.0, 0.0));
}

TEST(TorqueLoopResponse, BothThesisLoopsAreStableOnTheLoadAndLocked) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, 150.0);
  for (bool locked : {true, false}) {
    JointLoad load;
    load.locked = locked;
    for (const TorqueLoopDef& def : {eq21TorqueLoopDef(limit), eq22TorqueLoopDef(limit)}) {
      EXPECT_LT(spectralRadius(liftTorqueLoop(def, 0, JointSensingDef{}, load)), 1.0);
    }
  }
  // far too much gain for 2 ms of delay: the lifted model sees the instability
  TorqueLoopDef hot = eq21TorqueLoopDef(limit);
  hot.kp[0] *= 8.0;
  hot.ki[0] *= 8.0;
  EXPECT_GT(spectralRadius(liftTorqueLoop(hot, 0, JointSensingDef{}, JointLoad{})), 1.0);
}

TEST(TorqueLoopResponse, VelocityCompensationActsOnlyThroughTheMovingLoad) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, 150.0);
  TorqueLoopDef with = eq21TorqueLoopDef(limit), without = with;
  without.k_vc[0] = 0.0;
  JointLoad locked;
  locked.locked = true;
  const JointSensingDef s;
  EXPECT_NEAR(std::abs(torqueLoopResponse(liftTorqueLoop(with, 0, s, locked), 5.0) -
                       torqueLoopResponse(liftTorqueLoop(without, 0, s, locked), 5.0)),
              0.0, 1e-14);
  const JointLoad moving;
  EXPECT_GT(std::abs(torqueLoopResponse(liftTorqueLoop(with, 0, s, moving), 5.0) -
                     torqueLoopResponse(liftTorqueLoop(without, 0, s, moving), 5.0)),
            0.05);
}

TEST(TorqueLoopResponse, BandwidthOfASlowFirstOrderActuatorIsItsCornerFrequency) {
  // open loop (k_ff = 1, no feedback), T_a = 50 ms: 1/(1 + s T_a) has its -3 dB point at
  // 1/(2 pi T_a) = 3.183 Hz; 1 ms steps and the tick average shift it by far less than 1 %
  TorqueLoopGains g;
  g.kp = g.ki = g.kd = 0.0;
  g.k_ff = 1.0;
  HydraulicPlant p;
  p.time_constant = 0.05;
  TorqueLoopDef def = makeTorqueLoopDef(Eigen::VectorXd::Constant(1, 100.0), g, p);
  def.inner_rate = 1000.0;
  def.delay_steps = 0;
  JointLoad locked;
  locked.locked = true;
  const double bw = bandwidthHz(liftTorqueLoop(def, 0, JointSensingDef{}, locked));
  EXPECT_NEAR(bw, 1.0 / (2.0 * std::numbers::pi * 0.05), 0.01 * bw);
  const LiftedTorqueLoop lifted = liftTorqueLoop(def, 0, JointSensingDef{}, locked);
  EXPECT_NEAR(std::abs(torqueLoopResponse(lifted, bw)), std::sqrt(0.5), 1e-6);
  // the ideal source never drops
  EXPECT_EQ(bandwidthHz(liftTorqueLoop(idealTorqueSourceDef(Eigen::VectorXd::Ones(1)), 0,
                                       JointSensingDef{}, locked)),
            500.0);
}

TEST(TorqueLoopResponse, RejectsUnusableSettings) {
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, 150.0);
  TorqueLoopDef def = eq22TorqueLoopDef(limit);
  def.inner_rate = 2500.0;  // 2.5 inner steps per 1 kHz tick
  EXPECT_THROW(liftTorqueLoop(def, 0, JointSensingDef{}, JointLoad{}), std::invalid_argument);
  EXPECT_THROW(liftTorqueLoop(eq22TorqueLoopDef(limit), 1, JointSensingDef{}, JointLoad{}),
               std::invalid_argument);
  JointLoad bad;
  bad.inertia = 0.0;
  EXPECT_THROW(liftTorqueLoop(eq22TorqueLoopDef(limit), 0, JointSensingDef{}, bad),
               std::invalid_argument);
  const LiftedTorqueLoop ok = liftTorqueLoop(eq22TorqueLoopDef(limit), 0, JointSensingDef{}, JointLoad{});
  EXPECT_THROW(torqueLoopResponse(ok, 500.0), std::invalid_argument);
  EXPECT_THROW(torqueLoopResponse(ok, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
