#pragma once
// Joint sensing model of the hydraulic robot (thesis sec. 2.1). Joint positions come from
// potentiometers, which are noisy. Velocities are the finite difference of those positions,
// or, as an option, a noisy direct measurement. Both signals are low-passed independently
// by 2nd-order Butterworth filters (25 Hz at 1 kHz). Each stage can be switched off;
// idealJointSensingDef() passes the true state through.
#include <cstdint>

#include <Eigen/Core>

#include "control/actuator/butterworth.hpp"
#include "control/actuator/gaussian_noise.hpp"

namespace pushsim::control {

enum class VelocitySource {
  FiniteDifference,  // (q_meas[k] - q_meas[k-1]) * rate, as on the robot
  Measured,          // true velocity plus velocity_noise_std noise
};

/// Immutable sensing settings, shared by all joints.
struct JointSensingDef {
  double rate = 1000.0;                 // sample rate; senseJoints is called once a sample [Hz]
  double position_noise_std = 5e-4;     // potentiometer noise, std dev [rad]
  double velocity_noise_std = 0.0;      // VelocitySource::Measured only, std dev [rad/s]
  VelocitySource velocity_source = VelocitySource::FiniteDifference;
  bool filter_position = true;          // Butterworth on the position
  bool filter_velocity = true;          // Butterworth on the velocity
  double cutoff = 25.0;                 // Butterworth cutoff, both signals [Hz]
  std::uint64_t seed = 1;               // noise seed; the same seed gives the same noise
};

/// Sensing that returns the true joint state: no noise, no filters, measured velocity.
JointSensingDef idealJointSensingDef();

/// @throws std::invalid_argument naming the field (e.g. "JointSensingDef.cutoff").
void validateJointSensingDef(const JointSensingDef& def);

/// Mutable sensing state of n joints.
struct JointSensingState {
  Eigen::VectorXd q;        // sensed joint positions [rad]
  Eigen::VectorXd qdot;     // sensed joint velocities [rad/s]
  Eigen::VectorXd q_raw;    // noisy, unfiltered positions of this sample [rad]
  Eigen::VectorXd q_raw_prev;  // the same one sample earlier [rad]
  Eigen::VectorXd qdot_raw;    // unfiltered velocities of this sample [rad/s]
  BiquadBank position_filter;
  BiquadBank velocity_filter;
  GaussianNoise noise;
  std::int64_t samples = 0;  // samples taken so far
};

/// Validates `def` and returns the state of `n` joints before the first sample.
/// @throws std::invalid_argument as validateJointSensingDef, or if n < 0.
JointSensingState makeJointSensingState(const JointSensingDef& def, int n);

/// Takes one sample of the true joint state `q` [rad], `qdot` [rad/s] and writes the
/// sensed values to state.q, state.qdot. On the first sample the filters start in steady
/// state at that sample, and the finite-difference velocity is 0 (a robot starts at rest).
/// Allocation-free. @pre state made from def.
/// @throws std::invalid_argument if q or qdot has the wrong size.
void senseJoints(const JointSensingDef& def, JointSensingState& state,
                 const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qdot);

}  // namespace pushsim::control
