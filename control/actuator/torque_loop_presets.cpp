#include "control/actuator/torque_loop_presets.hpp"

#include <stdexcept>

namespace pushsim::control {

TorqueLoopGains crossoverGains(double crossover, const HydraulicPlant& plant) {
  if (!(plant.time_constant > 0.0)) {
    throw std::invalid_argument(
        "HydraulicPlant.time_constant: the eq. 2.1/2.2 presets need T_a > 0 s");
  }
  TorqueLoopGains g;
  g.kp = crossover * plant.time_constant;
  g.ki = crossover;
  g.kd = 0.0;
  g.k_ff = 0.0;
  g.bias = -plant.valve_offset;
  return g;
}

TorqueLoopDef eq21TorqueLoopDef(const Eigen::VectorXd& effort_limit, const HydraulicPlant& plant) {
  TorqueLoopGains g = crossoverGains(kEq21Crossover, plant);
  g.k_vc = plant.piston_gain;
  TorqueLoopDef def = makeTorqueLoopDef(effort_limit, g, plant);
  def.inner_rate = 1000.0;
  def.delay_steps = 2;
  validateTorqueLoopDef(def);
  return def;
}

TorqueLoopDef eq22TorqueLoopDef(const Eigen::VectorXd& effort_limit, const HydraulicPlant& plant) {
  TorqueLoopGains g = crossoverGains(kEq22Crossover, plant);
  g.k_vc = 0.0;
  TorqueLoopDef def = makeTorqueLoopDef(effort_limit, g, plant);
  def.inner_rate = 5000.0;
  def.delay_steps = 1;
  validateTorqueLoopDef(def);
  return def;
}

TorqueLoopDef idealTorqueSourceDef(const Eigen::VectorXd& effort_limit) {
  TorqueLoopDef def = makeTorqueLoopDef(effort_limit);
  def.source = TorqueSource::Ideal;
  validateTorqueLoopDef(def);
  return def;
}

}  // namespace pushsim::control
