#include "control/actuator/joint_sensing.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

void check(const char* field, double value, bool ok, const char* requirement) {
  if (!std::isfinite(value) || !ok) {
    throw std::invalid_argument(std::string("JointSensingDef.") + field + ": must be " +
                                requirement + ", got " + std::to_string(value));
  }
}

}  // namespace

JointSensingDef idealJointSensingDef() {
  JointSensingDef def;
  def.position_noise_std = 0.0;
  def.velocity_noise_std = 0.0;
  def.velocity_source = VelocitySource::Measured;
  def.filter_position = false;
  def.filter_velocity = false;
  return def;
}

void validateJointSensingDef(const JointSensingDef& def) {
  check("rate", def.rate, def.rate > 0.0, "> 0 Hz");
  check("position_noise_std", def.position_noise_std, def.position_noise_std >= 0.0, ">= 0 rad");
  check("velocity_noise_std", def.velocity_noise_std, def.velocity_noise_std >= 0.0,
        ">= 0 rad/s");
  if (def.velocity_source != VelocitySource::FiniteDifference &&
      def.velocity_source != VelocitySource::Measured) {
    throw std::invalid_argument("JointSensingDef.velocity_source: not a known VelocitySource");
  }
  if (def.filter_position || def.filter_velocity) {
    check("cutoff", def.cutoff, def.cutoff > 0.0 && def.cutoff < 0.5 * def.rate,
          "in (0, rate / 2) Hz");
  }
}

JointSensingState makeJointSensingState(const JointSensingDef& def, int n) {
  validateJointSensingDef(def);
  if (n < 0) throw std::invalid_argument("makeJointSensingState: joint count must be >= 0");
  const BiquadCoeffs coeffs = (def.filter_position || def.filter_velocity)
                                  ? designButterworthLowpass2(def.cutoff, def.rate)
                                  : BiquadCoeffs{};
  JointSensingState s;
  s.q = Eigen::VectorXd::Zero(n);
  s.qdot = Eigen::VectorXd::Zero(n);
  s.q_raw = Eigen::VectorXd::Zero(n);
  s.q_raw_prev = Eigen::VectorXd::Zero(n);
  s.qdot_raw = Eigen::VectorXd::Zero(n);
  s.position_filter = makeBiquadBank(coeffs, n);
  s.velocity_filter = makeBiquadBank(coeffs, n);
  s.noise.reseed(def.seed);
  return s;
}

void senseJoints(const JointSensingDef& def, JointSensingState& s,
                 const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qdot) {
  const Eigen::Index n = s.q.size();
  if (q.size() != n || qdot.size() != n) {
    throw std::invalid_argument("senseJoints: q has " + std::to_string(q.size()) +
                                " and qdot " + std::to_string(qdot.size()) +
                                " entries, expected " + std::to_string(n));
  }
  const bool first = s.samples == 0;

  // noise is drawn in a fixed order (positions, then velocities) so a seed fixes the run
  for (Eigen::Index i = 0; i < n; ++i) {
    s.q_raw[i] = q[i];
    if (def.position_noise_std > 0.0) s.q_raw[i] += def.position_noise_std * s.noise.next();
  }
  if (def.velocity_source == VelocitySource::FiniteDifference) {
    if (first) {
      s.qdot_raw.setZero();
    } else {
      s.qdot_raw = (s.q_raw - s.q_raw_prev) * def.rate;
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      s.qdot_raw[i] = qdot[i];
      if (def.velocity_noise_std > 0.0) s.qdot_raw[i] += def.velocity_noise_std * s.noise.next();
    }
  }
  s.q_raw_prev = s.q_raw;

  if (def.filter_position) {
    if (first) resetBiquadBank(s.position_filter, s.q_raw);
    filterBiquadBank(s.position_filter, s.q_raw, s.q);
  } else {
    s.q = s.q_raw;
  }
  if (def.filter_velocity) {
    if (first) resetBiquadBank(s.velocity_filter, s.qdot_raw);
    filterBiquadBank(s.velocity_filter, s.qdot_raw, s.qdot);
  } else {
    s.qdot = s.qdot_raw;
  }
  ++s.samples;
}

}  // namespace pushsim::control
