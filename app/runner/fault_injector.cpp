#include "app/runner/fault_injector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/random/splitmix64.hpp"

namespace pushsim::app {

using engine::FaultDef;
using engine::FaultType;

FaultInjector::FaultInjector(const control::Model& model, std::vector<FaultDef> faults, int left_foot_body,
                             int right_foot_body)
    : nq_(model.nq), nv_(model.nv), nj_(model.nj), faults_(std::move(faults)) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  bound_.resize(faults_.size());
  active_.assign(faults_.size(), 0.0);
  first_.assign(faults_.size(), nan);
  last_.assign(faults_.size(), nan);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultDef& f = faults_[i];
    engine::validateFaultDef(f);
    Bound& b = bound_[i];
    if (!f.joint.empty()) {
      b.joint = model.findJoint(f.joint);
      if (b.joint < 0) throw std::invalid_argument("fault '" + f.name + "': joint: the robot has no joint '" + f.joint + "'");
    }
    if (f.type == FaultType::FootSensorZero || f.type == FaultType::Friction) {
      b.body = f.foot == "left" ? left_foot_body : right_foot_body;
    }
    if (f.type == FaultType::Payload) {
      const int frame = model.findFrame(f.link);
      if (frame < 0) throw std::invalid_argument("fault '" + f.name + "': link: the robot has no link '" + f.link + "'");
      b.body = model.frames[static_cast<std::size_t>(frame)].body;
    }
    b.rng = f.seed;
  }
}

// Box-Muller on two SplitMix64 draws: a stream that replays on every machine
double FaultInjector::gaussian(std::uint64_t& state) {
  const double u1 = 1.0 - control::unitInterval(control::splitMix64(state));  // (0, 1]
  const double u2 = control::unitInterval(control::splitMix64(state));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

void FaultInjector::mark(std::size_t i, double t) {
  active_[i] = 1.0;
  if (std::isnan(first_[i])) first_[i] = t;
  last_[i] = t;
}

void FaultInjector::corruptSensors(double t, control::Sensors& s) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultDef& f = faults_[i];
    Bound& b = bound_[i];
    const bool on = engine::faultActive(f, t);
    active_[i] = 0.0;
    if (f.type == FaultType::SensorStuck && !on) b.holding = false;
    if (!on) continue;
    // the actuator and world faults are marked here too: every fault's flag is set once a tick
    mark(i, t);
    const Eigen::Index qi = nq_ - nj_ + b.joint, vi = nv_ - nj_ + b.joint;
    switch (f.type) {
      case FaultType::SensorStuck:
        if (!b.holding) {
          b.held_q = s.q[qi];
          b.holding = true;
        }
        s.q[qi] = b.held_q;
        s.v[vi] = 0.0;
        break;
      case FaultType::SensorBias:
        s.q[qi] += f.bias;
        break;
      case FaultType::SensorNoise:
        s.q[qi] += f.std_q * gaussian(b.rng);
        s.v[vi] += f.std_v * gaussian(b.rng);
        break;
      case FaultType::FootSensorZero:
        if (f.foot == "left") {
          s.left_foot_normal_force = 0.0;
          s.left_foot_cop_W.setConstant(std::numeric_limits<double>::quiet_NaN());
        } else {
          s.right_foot_normal_force = 0.0;
          s.right_foot_cop_W.setConstant(std::numeric_limits<double>::quiet_NaN());
        }
        break;
      default:
        break;
    }
  }
}

void FaultInjector::corruptTorques(double t, Eigen::VectorXd& tau) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultDef& f = faults_[i];
    if (!engine::faultActive(f, t)) continue;
    const int j = bound_[i].joint;
    if (f.type == FaultType::TorqueLoss) tau[j] = 0.0;
    if (f.type == FaultType::TorqueLimit) tau[j] = std::clamp(tau[j], -f.limit, f.limit);
  }
}

void FaultInjector::applyToWorld(double t, engine::PhysicsWorld& world) {
  // ice: the product of the factors active under each foot (overlapping patches compose)
  double factor[2] = {1.0, 1.0};
  int body[2] = {-1, -1};
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultDef& f = faults_[i];
    Bound& b = bound_[i];
    const bool on = engine::faultActive(f, t);
    if (f.type == FaultType::Friction) {
      const int s = f.foot == "left" ? 0 : 1;
      body[s] = b.body;
      if (on) factor[s] *= f.friction;
    } else if (f.type == FaultType::Payload && on != b.applied) {
      world.addBodyMass(b.body, on ? f.mass : -f.mass);
      b.applied = on;
    }
  }
  for (int s = 0; s < 2; ++s) {
    if (body[s] < 0 || factor[s] == friction_[s]) continue;
    world.setBodyFriction(body[s], factor[s]);
    friction_[s] = factor[s];
  }
}

}  // namespace pushsim::app
