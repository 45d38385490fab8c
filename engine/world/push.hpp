#pragma once
// Scripted pushes: a force profile applied at a point of a link, resampled to the physics
// period so that the impulse delivered equals the profile's integral exactly.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace pushsim::engine {

/// A recorded force profile: samples of a world-frame force, linear between samples,
/// zero before the first and after the last sample.
struct RecordedProfile {
  std::string source;       // file it was read from, for messages
  std::vector<double> t;    // time since the push start, strictly increasing [s]
  std::vector<Eigen::Vector3d> f_W;  // force [N]
  // optional application points in the link frame [m]; empty to use PushDef::p_L
  std::vector<Eigen::Vector3d> p_L;
};

enum class PushProfileType { Constant, HalfSine, Recorded };

struct PushDef {
  std::string name;               // label in logs and overlays
  std::string link;               // URDF link (any frame of the Model) that is pushed
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  // application point in the link frame [m]
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitY();  // unit force direction (not
                                                           // used by recorded profiles)
  double start = 0.0;             // [s]
  PushProfileType profile = PushProfileType::Constant;
  double force = 0.0;             // constant: magnitude; half-sine: peak [N]
  double duration = 0.0;          // constant and half-sine [s]
  double scale = 1.0;             // multiplies the recorded force [-]
  RecordedProfile recorded;       // recorded profiles only
};

/// @throws std::invalid_argument naming the push and the field.
void validatePushDef(const PushDef& push);

/// The mean force of the push over [t0, t1], world frame [N]: the impulse over the interval
/// divided by its length. Exact for all profile types.
Eigen::Vector3d meanPushForce(const PushDef& push, double t0, double t1);

/// The application point in the link frame at time t [m].
Eigen::Vector3d pushPoint(const PushDef& push, double t);

/// The whole impulse of the push, world frame [N s] (closed form).
Eigen::Vector3d totalImpulse(const PushDef& push);

/// The time after which the push is zero [s].
double pushEnd(const PushDef& push);

/// The largest force magnitude of the profile [N].
double peakForce(const PushDef& push);

}  // namespace pushsim::engine
