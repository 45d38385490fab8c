#include "control/actuator/torque_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument("TorqueLoopDef." + field + ": " + what);
}

void checkScalar(const char* field, double value, bool ok, const char* requirement) {
  if (!std::isfinite(value) || !ok) fail(field, std::string("must be ") + requirement +
                                                    ", got " + std::to_string(value));
}

enum class Sign { Any, NonNegative, Positive };

void checkVector(const char* field, const Eigen::VectorXd& v, Eigen::Index n, Sign sign) {
  if (v.size() != n) {
    fail(field, "has " + std::to_string(v.size()) + " entries, expected one per joint (" +
                    std::to_string(n) + ", the size of effort_limit)");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string name = std::string(field) + "[" + std::to_string(i) + "]";
    const double x = v[i];
    if (!std::isfinite(x)) fail(name, "is not finite");
    if (sign == Sign::NonNegative && x < 0.0) fail(name, "must be >= 0, got " + std::to_string(x));
    if (sign == Sign::Positive && x <= 0.0) fail(name, "must be > 0, got " + std::to_string(x));
  }
}

void checkInputSize(const char* what, Eigen::Index got, Eigen::Index n) {
  if (got != n) {
    throw std::invalid_argument(std::string("stepTorqueLoop: ") + what + " has " +
                                std::to_string(got) + " entries, expected " + std::to_string(n));
  }
}

}  // namespace

TorqueLoopDef makeTorqueLoopDef(const Eigen::VectorXd& effort_limit,
                                const TorqueLoopGains& gains,
                                const HydraulicPlant& plant) {
  const Eigen::Index n = effort_limit.size();
  TorqueLoopDef def;
  def.effort_limit = effort_limit;
  def.kp = Eigen::VectorXd::Constant(n, gains.kp);
  def.ki = Eigen::VectorXd::Constant(n, gains.ki);
  def.kd = Eigen::VectorXd::Constant(n, gains.kd);
  def.k_ff = Eigen::VectorXd::Constant(n, gains.k_ff);
  if (!(plant.reference_effort > 0.0) || !std::isfinite(plant.reference_effort)) {
    throw std::invalid_argument("HydraulicPlant.reference_effort must be > 0 N m, got " +
                                std::to_string(plant.reference_effort));
  }
  const Eigen::ArrayXd size = effort_limit.array() / plant.reference_effort;
  def.k_vc = (gains.k_vc * size.square()).matrix();
  def.bias = (gains.bias * size).matrix();
  def.time_constant = Eigen::VectorXd::Constant(n, plant.time_constant);
  def.piston_gain = (plant.piston_gain * size.square()).matrix();
  def.valve_offset = (plant.valve_offset * size).matrix();
  return def;
}

void validateTorqueLoopDef(const TorqueLoopDef& def) {
  if (def.source != TorqueSource::Ideal && def.source != TorqueSource::Hydraulic) {
    fail("source", "is not a known TorqueSource");
  }
  checkScalar("inner_rate", def.inner_rate, def.inner_rate > 0.0, "> 0 Hz");
  if (def.delay_steps < 0 || def.delay_steps > 100000) {
    fail("delay_steps", "must lie in [0, 100000] inner steps, got " +
                            std::to_string(def.delay_steps));
  }
  checkScalar("valve_limit_ratio", def.valve_limit_ratio, def.valve_limit_ratio >= 1.0, ">= 1");
  const Eigen::Index n = def.effort_limit.size();
  checkVector("effort_limit", def.effort_limit, n, Sign::Positive);
  checkVector("kp", def.kp, n, Sign::NonNegative);
  checkVector("ki", def.ki, n, Sign::NonNegative);
  checkVector("kd", def.kd, n, Sign::NonNegative);
  checkVector("k_ff", def.k_ff, n, Sign::Any);
  checkVector("k_vc", def.k_vc, n, Sign::Any);
  checkVector("bias", def.bias, n, Sign::Any);
  checkVector("time_constant", def.time_constant, n, Sign::NonNegative);
  checkVector("piston_gain", def.piston_gain, n, Sign::Any);
  checkVector("valve_offset", def.valve_offset, n, Sign::Any);
}

TorqueLoopState makeTorqueLoopState(const TorqueLoopDef& def) {
  validateTorqueLoopDef(def);
  const Eigen::Index n = def.effort_limit.size();
  const double h = 1.0 / def.inner_rate;
  TorqueLoopState s;
  s.tau_applied = Eigen::VectorXd::Zero(n);
  s.tau = Eigen::VectorXd::Zero(n);
  s.integral = Eigen::VectorXd::Zero(n);
  s.tau_prev = Eigen::VectorXd::Zero(n);
  s.delay_line = Eigen::MatrixXd::Zero(n, def.delay_steps);
  s.decay.resize(n);
  s.hold_weight.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ta = def.time_constant[i];
    // exact step of T_a dtau/dt = -tau + target over h: tau' = a tau + (1 - a) target;
    // its time integral is target h + (tau - target) T_a (1 - a)
    const double a = ta > 0.0 ? std::exp(-h / ta) : 0.0;
    s.decay[i] = a;
    s.hold_weight[i] = h - ta * (1.0 - a);
  }
  s.tau_des_sat = Eigen::VectorXd::Zero(n);
  s.tau_sum = Eigen::VectorXd::Zero(n);
  return s;
}

void resetTorqueLoop(const TorqueLoopDef& def, TorqueLoopState& s,
                     const Eigen::Ref<const Eigen::VectorXd>& tau0) {
  const Eigen::Index n = def.effort_limit.size();
  if (tau0.size() != n) {
    throw std::invalid_argument("resetTorqueLoop: tau0 has " + std::to_string(tau0.size()) +
                                " entries, expected " + std::to_string(n));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = std::clamp(tau0[i], -def.effort_limit[i], def.effort_limit[i]);
    s.tau[i] = t;
    s.tau_prev[i] = t;
    s.tau_applied[i] = t;
    // at rest the plant holds t when the valve sees v = t - beta, so the PID must output it
    const double u = t - def.valve_offset[i];
    s.delay_line.row(i).setConstant(u);
    const double rest = u - def.k_ff[i] * t - def.bias[i];
    s.integral[i] = def.ki[i] > 0.0 ? rest / def.ki[i] : 0.0;
  }
  s.time_carry = 0.0;
}

void stepTorqueLoop(const TorqueLoopDef& def, TorqueLoopState& s,
                    const Eigen::Ref<const Eigen::VectorXd>& tau_des,
                    const Eigen::Ref<const Eigen::VectorXd>& qdot,
                    const Eigen::Ref<const Eigen::VectorXd>& qdot_meas, double duration) {
  const Eigen::Index n = def.effort_limit.size();
  checkInputSize("tau_des", tau_des.size(), n);
  checkInputSize("qdot", qdot.size(), n);
  checkInputSize("qdot_meas", qdot_meas.size(), n);
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("stepTorqueLoop: duration must be finite and > 0 s, got " +
                                std::to_string(duration));
  }

  // the controller's command is limited to what the actuator can deliver
  for (Eigen::Index i = 0; i < n; ++i) {
    double t = tau_des[i];
    if (!std::isfinite(t)) {
      ++s.nonfinite_inputs;
      t = 0.0;
    }
    s.tau_des_sat[i] = std::clamp(t, -def.effort_limit[i], def.effort_limit[i]);
  }

  if (def.source == TorqueSource::Ideal) {
    s.tau = s.tau_des_sat;
    s.tau_prev = s.tau_des_sat;
    s.tau_applied = s.tau_des_sat;
    return;
  }

  const double h = 1.0 / def.inner_rate;
  // whole inner steps in the time advanced so far; the tolerance keeps a duration that is
  // an exact multiple of h from losing a step to rounding
  const double available = s.time_carry + duration;
  const auto steps = static_cast<std::int64_t>(std::floor(available / h + 1e-9));
  s.time_carry = std::max(0.0, available - static_cast<double>(steps) * h);
  if (steps == 0) {
    s.tau_applied = s.tau;
    return;
  }

  const int d = def.delay_steps;
  s.tau_sum.setZero();
  for (std::int64_t k = 0; k < steps; ++k) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double limit = def.effort_limit[i];
      const double u_max = def.valve_limit_ratio * limit;
      const double tau = s.tau[i];
      const double e = s.tau_des_sat[i] - tau;
      const double integral_next = s.integral[i] + e * h;
      const double rate = (tau - s.tau_prev[i]) / h;
      const double u_free = def.k_ff[i] * s.tau_des_sat[i] + def.kp[i] * e +
                            def.ki[i] * integral_next - def.kd[i] * rate +
                            def.k_vc[i] * qdot_meas[i] + def.bias[i];
      const double u = std::clamp(u_free, -u_max, u_max);
      // anti-windup: integrate unless saturated with the error pushing further out
      const bool winding = (u_free > u && e > 0.0) || (u_free < u && e < 0.0);
      if (!winding) s.integral[i] = integral_next;

      double v = u;
      if (d > 0) {
        v = s.delay_line(i, s.delay_head);
        s.delay_line(i, s.delay_head) = u;
      }
      const double target = v + def.valve_offset[i] - def.piston_gain[i] * qdot[i];
      const double a = s.decay[i];
      s.tau_sum[i] += s.hold_weight[i] * target + (h - s.hold_weight[i]) * tau;
      s.tau_prev[i] = tau;
      s.tau[i] = std::clamp(a * tau + (1.0 - a) * target, -limit, limit);
    }
    if (d > 0) s.delay_head = (s.delay_head + 1) % d;
  }
  s.inner_steps += steps;

  const double span = static_cast<double>(steps) * h;
  for (Eigen::Index i = 0; i < n; ++i) {
    s.tau_applied[i] =
        std::clamp(s.tau_sum[i] / span, -def.effort_limit[i], def.effort_limit[i]);
  }
}

}  // namespace pushsim::control
