#pragma once
// Faults the robot must survive (a scenario's `faults:` section): a joint's actuator or sensor
// failing for a while, a foot's force sensor reading nothing, ice under a foot, a payload. Each
// is data with a time window; app/runner/fault_injector applies them between the physics, the
// sensing model and the controller, so a controller meets them the way it would on hardware:
// it is not told. Every fault is recorded in log.csv (`fault_<name>`, 1 while active) and
// listed in summary.json.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace pushsim::engine {

enum class FaultType {
  TorqueLoss,      // the joint's actuator gives no torque
  TorqueLimit,     // the joint's torque is saturated at +-limit [N m]
  SensorStuck,     // the joint's encoder holds its reading at the onset; its velocity reads 0
  SensorBias,      // the joint's position reads `bias` [rad] off
  SensorNoise,     // the joint's position and velocity read with white Gaussian noise
  FootSensorZero,  // a foot's force sensor reads no force (and no CoP)
  Friction,        // the friction under a foot is `friction` times the surface's (ice: 0.1)
  Payload,         // `mass` [kg] is added to a link at its centre of mass
};

const char* toString(FaultType type);
/// "torque_loss", ...; none for an unknown name.
std::optional<FaultType> parseFaultType(std::string_view name);
/// Every type name, comma separated, for messages.
const char* faultTypeNames();

struct FaultDef {
  std::string name;  // label in logs, unique in the scenario
  FaultType type = FaultType::TorqueLoss;
  double start = 0.0;  // [s], >= 0
  double duration = std::numeric_limits<double>::infinity();  // [s], > 0; inf: to the end
  std::string joint;   // torque_loss, torque_limit, sensor_*: an actuated joint
  std::string foot;    // foot_sensor_zero, friction: "left" or "right"
  std::string link;    // payload: a link of the model
  double limit = 0.0;     // torque_limit: [N m], >= 0
  double bias = 0.0;      // sensor_bias: [rad]
  double std_q = 0.0;     // sensor_noise: position noise [rad], >= 0
  double std_v = 0.0;     // sensor_noise: velocity noise [rad/s], >= 0
  std::uint64_t seed = 1; // sensor_noise: its stream
  double friction = 0.1;  // friction: the factor on the surface's coefficient, >= 0
  double mass = 0.0;      // payload: [kg], > 0
};

/// @throws std::invalid_argument naming the fault and the field ("fault 'ice': friction: ...").
void validateFaultDef(const FaultDef& fault);

/// Whether the fault acts at time t [s]: start <= t < start + duration.
inline bool faultActive(const FaultDef& f, double t) { return t >= f.start && t - f.start < f.duration; }

/// The end of its window [s]; inf when it lasts to the end.
inline double faultEnd(const FaultDef& f) { return f.start + f.duration; }

/// What the fault acts on, for messages and the summary: the joint, "left foot", the link.
std::string faultTarget(const FaultDef& f);

}  // namespace pushsim::engine
