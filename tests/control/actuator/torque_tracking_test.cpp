#include "control/actuator/torque_tracking.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "control/actuator/torque_loop_presets.hpp"

namespace pushsim::control {
namespace {

const Eigen::VectorXd kLimit = Eigen::VectorXd::Constant(1, 150.0);

TorqueTrackingDef noiseFree(double frequency) {
  TorqueTrackingDef def;
  def.frequency = frequency;
  def.sensing.position_noise_std = 0.0;
  return def;
}

// thesis Fig. 2.2: the simulated sine tracking of both loops matches the loop's transfer
// function (the simulation has saturation, anti-windup and a ring buffer; the analytic
// model is the lifted linear system, built separately)
TEST(TorqueTracking, Fig22MeasuredRatioAndLagMatchTheTransferFunction) {
  for (double f : {2.0, 5.0, 12.0}) {
    for (const TorqueLoopDef& loop : {eq21TorqueLoopDef(kLimit), eq22TorqueLoopDef(kLimit)}) {
      const TorqueTrackingResult r = runTorqueTracking(noiseFree(f), loop);
      EXPECT_NEAR(r.amplitude_ratio, r.analytic_ratio, 1e-6) << loop.inner_rate << " Hz, " << f;
      EXPECT_NEAR(r.phase_lag_deg, r.analytic_phase_lag_deg, 1e-4) << loop.inner_rate << ", " << f;
      EXPECT_NEAR(r.rms_error, r.analytic_rms_error, 1e-4 * r.analytic_rms_error);
      // a real lag and a real amplitude change: the experiment is not trivially ideal
      EXPECT_GT(r.phase_lag_deg, 0.5);
      EXPECT_GT(std::abs(1.0 - r.amplitude_ratio), 1e-3);
    }
  }
}

TEST(TorqueTracking, LockedJointMatchesToo) {
  TorqueTrackingDef def = noiseFree(20.0);
  def.load.locked = true;
  const TorqueTrackingResult r = runTorqueTracking(def, eq22TorqueLoopDef(kLimit));
  EXPECT_NEAR(r.amplitude_ratio, r.analytic_ratio, 1e-6);
  EXPECT_NEAR(r.phase_lag_deg, r.analytic_phase_lag_deg, 1e-4);
}

TEST(TorqueTracking, Fig22NewLoopTracksBetterThanTheOld) {
  for (const TorqueTrackingDef& def : {TorqueTrackingDef{}, noiseFree(5.0)}) {
    const TorqueTrackingResult old_loop = runTorqueTracking(def, eq21TorqueLoopDef(kLimit));
    const TorqueTrackingResult new_loop = runTorqueTracking(def, eq22TorqueLoopDef(kLimit));
    EXPECT_LT(new_loop.rms_error, 0.6 * old_loop.rms_error);
    EXPECT_LT(new_loop.phase_lag_deg, 0.5 * old_loop.phase_lag_deg);
    EXPECT_LT(new_loop.analytic_rms_error, 0.6 * old_loop.analytic_rms_error);
  }
}

TEST(TorqueTracking, VelocityNoiseReachesOnlyTheLoopWithVelocityCompensation) {
  const TorqueTrackingDef clean = noiseFree(5.0);
  TorqueTrackingDef noisy = clean;
  noisy.sensing.position_noise_std = 2e-3;
  const TorqueTrackingResult new_clean = runTorqueTracking(clean, eq22TorqueLoopDef(kLimit));
  const TorqueTrackingResult new_noisy = runTorqueTracking(noisy, eq22TorqueLoopDef(kLimit));
  EXPECT_EQ(new_clean.applied, new_noisy.applied);  // eq. 2.2 never reads the velocity
  const TorqueTrackingResult old_clean = runTorqueTracking(clean, eq21TorqueLoopDef(kLimit));
  const TorqueTrackingResult old_noisy = runTorqueTracking(noisy, eq21TorqueLoopDef(kLimit));
  EXPECT_GT(old_noisy.rms_error, old_clean.rms_error * 1.001);
  // the noise averages out of the sine fit: still close to the analytic response
  EXPECT_NEAR(old_noisy.amplitude_ratio, old_noisy.analytic_ratio, 0.01);
  EXPECT_NEAR(old_noisy.phase_lag_deg, old_noisy.analytic_phase_lag_deg, 0.5);
}

TEST(TorqueTracking, RejectsBadExperiments) {
  TorqueTrackingDef def;
  def.frequency = 600.0;
  EXPECT_THROW(runTorqueTracking(def, eq22TorqueLoopDef(kLimit)), std::invalid_argument);
  def = TorqueTrackingDef{};
  def.periods = 0;
  EXPECT_THROW(runTorqueTracking(def, eq22TorqueLoopDef(kLimit)), std::invalid_argument);
  EXPECT_THROW(runTorqueTracking(TorqueTrackingDef{},
                                 eq22TorqueLoopDef(Eigen::VectorXd::Constant(2, 150.0))),
               std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
