#include "control/actuator/actuation_params.hpp"

#include "control/actuator/torque_loop_presets.hpp"

namespace pushsim::control {
namespace {

using Shape = ParamSpec::Shape;

ParamSpec scalar(const char* key, double value, double lo, double hi, const char* unit,
                 const char* help) {
  return {key, Shape::Scalar, 1, value, lo, hi, unit, help};
}

ParamSpec choice(const char* key, int value, std::vector<std::string> names, const char* help) {
  ParamSpec s{key, Shape::Scalar, 1, static_cast<double>(value), 0.0,
              static_cast<double>(names.size() - 1), "", help};
  s.choices = std::move(names);
  return s;
}

double get(const ParamValues& v, const char* key) { return v.at(key)[0]; }

}  // namespace

std::vector<ParamSpec> actuationParamSpecs(LoopChoice loop, SensingChoice sensing) {
  const HydraulicPlant plant;
  const bool eq21 = loop == LoopChoice::Eq21;
  const bool robot = sensing == SensingChoice::Robot;
  const JointSensingDef sense = robot ? JointSensingDef{} : idealJointSensingDef();
  ParamSpec delay = scalar("delay_steps", eq21 ? 2.0 : 1.0, 0.0, 50.0, "inner steps",
                           "transport delay from the PID output to the valve");
  delay.integer = true;
  return {
      choice("loop", static_cast<int>(loop), {"ideal", "eq2_1", "eq2_2"},
             "torque source: ideal, old 1 kHz offboard loop (eq. 2.1), new 5 kHz onboard loop (eq. 2.2)"),
      scalar("inner_rate", eq21 ? 1000.0 : 5000.0, 100.0, 50000.0, "Hz",
             "rate of the inner torque PID and the actuator model"),
      delay,
      scalar("crossover", eq21 ? kEq21Crossover : kEq22Crossover, 1.0, 1e4, "rad/s",
             "crossover of the PI design rule: kp = crossover T_a, ki = crossover"),
      scalar("k_vc", eq21 ? plant.piston_gain : 0.0, 0.0, 1e3, "N m s/rad",
             "velocity compensation k_vc of eq. 2.1, at reference_effort (scaled as piston_gain)"),
      scalar("bias", -plant.valve_offset, -1e3, 1e3, "N m",
             "bias b of eqs. 2.1 and 2.2, at reference_effort (scaled as valve_offset)"),
      scalar("time_constant", plant.time_constant, 1e-5, 1.0, "s", "actuator bandwidth T_a"),
      scalar("piston_gain", plant.piston_gain, 0.0, 1e3, "N m s/rad",
             "torque lost per unit joint velocity (moving piston) of an actuator of "
             "reference_effort; a joint's is this x (effort / reference_effort)^2"),
      scalar("valve_offset", plant.valve_offset, -1e3, 1e3, "N m",
             "torque of a centred valve of an actuator of reference_effort; a joint's is this "
             "x effort / reference_effort"),
      scalar("reference_effort", plant.reference_effort, 1.0, 1e5, "N m",
             "effort limit of the actuator that piston_gain, valve_offset, k_vc and bias are "
             "given for"),
      choice("sensing", static_cast<int>(sensing), {"ideal", "robot"},
             "joint sensing: the true state, or potentiometers, differentiation and filters"),
      scalar("position_noise", sense.position_noise_std, 0.0, 0.1, "rad",
             "potentiometer noise, standard deviation"),
      choice("velocity", sense.velocity_source == VelocitySource::Measured ? 1 : 0,
             {"finite_difference", "measured"}, "joint velocity source"),
      scalar("velocity_noise", sense.velocity_noise_std, 0.0, 10.0, "rad/s",
             "noise of a measured velocity, standard deviation"),
      choice("filter_position", sense.filter_position ? 1 : 0, {"false", "true"},
             "2nd-order Butterworth on the joint positions"),
      choice("filter_velocity", sense.filter_velocity ? 1 : 0, {"false", "true"},
             "2nd-order Butterworth on the joint velocities"),
      scalar("cutoff", sense.cutoff, 0.1, 400.0, "Hz", "Butterworth cutoff"),
  };
}

LoopChoice loopChoice(const ParamValues& values) {
  return static_cast<LoopChoice>(static_cast<int>(get(values, "loop")));
}

SensingChoice sensingChoice(const ParamValues& values) {
  return static_cast<SensingChoice>(static_cast<int>(get(values, "sensing")));
}

TorqueLoopDef torqueLoopFromParams(const ParamValues& values, const Eigen::VectorXd& effort) {
  if (loopChoice(values) == LoopChoice::Ideal) return idealTorqueSourceDef(effort);
  HydraulicPlant plant;
  plant.time_constant = get(values, "time_constant");
  plant.piston_gain = get(values, "piston_gain");
  plant.valve_offset = get(values, "valve_offset");
  plant.reference_effort = get(values, "reference_effort");
  TorqueLoopGains gains = crossoverGains(get(values, "crossover"), plant);
  gains.k_vc = get(values, "k_vc");
  gains.bias = get(values, "bias");
  TorqueLoopDef def = makeTorqueLoopDef(effort, gains, plant);
  def.inner_rate = get(values, "inner_rate");
  def.delay_steps = static_cast<int>(get(values, "delay_steps"));
  validateTorqueLoopDef(def);
  return def;
}

JointSensingDef jointSensingFromParams(const ParamValues& values, double rate, std::uint64_t seed) {
  JointSensingDef def;
  def.rate = rate;
  def.seed = seed;
  def.position_noise_std = get(values, "position_noise");
  def.velocity_noise_std = get(values, "velocity_noise");
  def.velocity_source =
      get(values, "velocity") > 0.5 ? VelocitySource::Measured : VelocitySource::FiniteDifference;
  def.filter_position = get(values, "filter_position") > 0.5;
  def.filter_velocity = get(values, "filter_velocity") > 0.5;
  def.cutoff = get(values, "cutoff");
  validateJointSensingDef(def);
  return def;
}

void adoptChoiceDefaults(const ParamValues& before, ParamValues& after, int nj) {
  const ParamValues old_defaults = defaultParams(
      actuationParamSpecs(loopChoice(before), sensingChoice(before)), nj);
  const ParamValues new_defaults = defaultParams(
      actuationParamSpecs(loopChoice(after), sensingChoice(after)), nj);
  for (auto& [key, value] : after) {
    if (key == "loop" || key == "sensing") continue;
    const auto b = before.find(key);
    const auto o = old_defaults.find(key);
    const auto n = new_defaults.find(key);
    if (b == before.end() || o == old_defaults.end() || n == new_defaults.end()) continue;
    // untouched in this change and still at the old default
    const bool untouched = b->second.size() == value.size() && (b->second.array() == value.array()).all();
    const bool at_default = o->second.size() == value.size() && (o->second.array() == value.array()).all();
    if (untouched && at_default) value = n->second;
  }
}

}  // namespace pushsim::control
