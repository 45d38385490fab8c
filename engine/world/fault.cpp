#include "engine/world/fault.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pushsim::engine {
namespace {

constexpr struct {
  FaultType type;
  const char* name;
} kNames[] = {{FaultType::TorqueLoss, "torque_loss"},       {FaultType::TorqueLimit, "torque_limit"},
              {FaultType::SensorStuck, "sensor_stuck"},     {FaultType::SensorBias, "sensor_bias"},
              {FaultType::SensorNoise, "sensor_noise"},     {FaultType::FootSensorZero, "foot_sensor_zero"},
              {FaultType::Friction, "friction"},            {FaultType::Payload, "payload"}};

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

const char* toString(FaultType type) {
  for (const auto& n : kNames) {
    if (n.type == type) return n.name;
  }
  return "unknown";
}

std::optional<FaultType> parseFaultType(std::string_view name) {
  for (const auto& n : kNames) {
    if (name == n.name) return n.type;
  }
  return std::nullopt;
}

const char* faultTypeNames() {
  return "torque_loss, torque_limit, sensor_stuck, sensor_bias, sensor_noise, foot_sensor_zero, friction, payload";
}

std::string faultTarget(const FaultDef& f) {
  switch (f.type) {
    case FaultType::FootSensorZero:
    case FaultType::Friction: return f.foot + " foot";
    case FaultType::Payload: return f.link;
    default: return f.joint;
  }
}

void validateFaultDef(const FaultDef& f) {
  const std::string at = "fault '" + f.name + "': ";
  const auto fail = [&](const std::string& field, const std::string& what, double got) {
    throw std::invalid_argument(at + field + ": " + what + ", got " + number(got));
  };
  if (!(std::isfinite(f.start) && f.start >= 0.0)) fail("start", "must be finite and >= 0 [s]", f.start);
  if (!(f.duration > 0.0)) fail("duration", "must be > 0 [s]", f.duration);
  switch (f.type) {
    case FaultType::TorqueLoss:
    case FaultType::TorqueLimit:
    case FaultType::SensorStuck:
    case FaultType::SensorBias:
    case FaultType::SensorNoise:
      if (f.joint.empty()) throw std::invalid_argument(at + "joint: a " + toString(f.type) + " fault needs a joint");
      break;
    case FaultType::FootSensorZero:
    case FaultType::Friction:
      if (f.foot != "left" && f.foot != "right") {
        throw std::invalid_argument(at + "foot: expected left or right, got '" + f.foot + "'");
      }
      break;
    case FaultType::Payload:
      if (f.link.empty()) throw std::invalid_argument(at + "link: a payload needs a link");
      break;
  }
  if (f.type == FaultType::TorqueLimit && !(std::isfinite(f.limit) && f.limit >= 0.0)) {
    fail("limit", "must be finite and >= 0 [N m]", f.limit);
  }
  if (f.type == FaultType::SensorBias && !std::isfinite(f.bias)) fail("bias", "must be finite [rad]", f.bias);
  if (f.type == FaultType::SensorNoise) {
    if (!(std::isfinite(f.std_q) && f.std_q >= 0.0)) fail("std_q", "must be finite and >= 0 [rad]", f.std_q);
    if (!(std::isfinite(f.std_v) && f.std_v >= 0.0)) fail("std_v", "must be finite and >= 0 [rad/s]", f.std_v);
  }
  if (f.type == FaultType::Friction && !(std::isfinite(f.friction) && f.friction >= 0.0)) {
    fail("friction", "must be finite and >= 0 (a factor on the surface's coefficient)", f.friction);
  }
  if (f.type == FaultType::Payload && !(std::isfinite(f.mass) && f.mass > 0.0 && f.mass <= 1000.0)) {
    fail("mass", "must be in (0, 1000] [kg]", f.mass);
  }
}

}  // namespace pushsim::engine
