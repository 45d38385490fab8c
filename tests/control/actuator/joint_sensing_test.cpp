#include "control/actuator/joint_sensing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/actuator/sine_fit.hpp"

namespace pushsim::control {
namespace {

TEST(JointSensing, IdealSensingPassesTheTrueStateThrough) {
  const JointSensingDef def = idealJointSensingDef();
  JointSensingState s = makeJointSensingState(def, 3);
  Eigen::VectorXd q(3), qd(3);
  for (int k = 0; k < 10; ++k) {
    q << 0.1 * k, -0.3, std::sin(0.2 * k);
    qd << 1.0, 0.0, -2.5 * k;
    senseJoints(def, s, q, qd);
    EXPECT_EQ(s.q, q);
    EXPECT_EQ(s.qdot, qd);
  }
}

TEST(JointSensing, FiniteDifferenceOfARampIsItsSlope) {
  JointSensingDef def = idealJointSensingDef();
  def.velocity_source = VelocitySource::FiniteDifference;
  JointSensingState s = makeJointSensingState(def, 1);
  Eigen::VectorXd q(1), qd = Eigen::VectorXd::Zero(1);
  for (int k = 0; k < 20; ++k) {
    q[0] = 0.5 + 0.75 * k / def.rate;  // 0.75 rad/s
    senseJoints(def, s, q, qd);
    EXPECT_NEAR(s.qdot[0], k == 0 ? 0.0 : 0.75, 1e-9) << "sample " << k;
  }
}

TEST(JointSensing, PositionNoiseHasTheRequestedStandardDeviation) {
  JointSensingDef def = idealJointSensingDef();
  def.position_noise_std = 1e-3;
  JointSensingState s = makeJointSensingState(def, 2);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(2, 0.3), qd = Eigen::VectorXd::Zero(2);
  const int n = 50000;
  double sum = 0.0, sq = 0.0;
  for (int k = 0; k < n; ++k) {
    senseJoints(def, s, q, qd);
    for (int j = 0; j < 2; ++j) {
      const double e = s.q[j] - 0.3;
      sum += e;
      sq += e * e;
    }
  }
  const double m = 2.0 * n;
  EXPECT_NEAR(sum / m, 0.0, 5.0 * 1e-3 / std::sqrt(m));
  EXPECT_NEAR(std::sqrt(sq / m), 1e-3, 5.0 * 1e-3 / std::sqrt(2.0 * m));
}

TEST(JointSensing, FiltersStartInSteadyStateAndAttenuateAt25Hz) {
  JointSensingDef def = idealJointSensingDef();
  def.filter_position = true;
  def.filter_velocity = true;
  JointSensingState s = makeJointSensingState(def, 1);
  Eigen::VectorXd q(1), qd(1);
  // first sample: filters start at the sample, not at zero
  q[0] = 1.2;
  qd[0] = -0.4;
  senseJoints(def, s, q, qd);
  EXPECT_NEAR(s.q[0], 1.2, 1e-14);
  EXPECT_NEAR(s.qdot[0], -0.4, 1e-14);

  // a 25 Hz position sine comes out at 1/sqrt(2) of its amplitude
  std::vector<double> out;
  const int settle = 1000, window = 2000;
  for (int k = 1; k <= settle + window; ++k) {
    q[0] = 1.2 + 0.1 * std::sin(2 * std::numbers::pi * 25.0 * k / def.rate);
    senseJoints(def, s, q, qd);
    if (k > settle) out.push_back(s.q[0]);
  }
  const SineFit fit = fitSine(out, (settle + 1) / def.rate, 1.0 / def.rate, 25.0);
  EXPECT_NEAR(fit.amplitude, 0.1 * std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(fit.offset, 1.2, 1e-9);
}

TEST(JointSensing, SameSeedGivesTheSameMeasurements) {
  JointSensingDef def;  // robot-like defaults: noise, finite differences, filters
  JointSensingState a = makeJointSensingState(def, 4), b = makeJointSensingState(def, 4);
  def.seed = 99;
  JointSensingState c = makeJointSensingState(def, 4);
  Eigen::VectorXd q(4), qd = Eigen::VectorXd::Zero(4);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    q << 0.01 * k, 0.2, -0.1, 0.0;
    senseJoints(JointSensingDef{}, a, q, qd);
    senseJoints(JointSensingDef{}, b, q, qd);
    senseJoints(def, c, q, qd);
    EXPECT_EQ(a.q, b.q);
    EXPECT_EQ(a.qdot, b.qdot);
    differs = differs || a.q != c.q;
  }
  EXPECT_TRUE(differs);
}

TEST(JointSensing, BadSettingsAndSizesThrowNamingTheField) {
  JointSensingDef def;
  def.cutoff = 600.0;
  try {
    makeJointSensingState(def, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("JointSensingDef.cutoff"), std::string::npos);
  }
  def = JointSensingDef{};
  def.position_noise_std = -1.0;
  EXPECT_THROW(validateJointSensingDef(def), std::invalid_argument);
  def = JointSensingDef{};
  def.rate = 0.0;
  EXPECT_THROW(validateJointSensingDef(def), std::invalid_argument);
  JointSensingState s = makeJointSensingState(JointSensingDef{}, 2);
  EXPECT_THROW(senseJoints(JointSensingDef{}, s, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
