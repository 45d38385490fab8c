#include "control/actuator/torque_tracking.hpp"

#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

#include "control/actuator/sine_fit.hpp"

namespace pushsim::control {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// phase difference wrapped to (-180, 180] degrees
double wrapDeg(double deg) {
  double w = std::remainder(deg, 360.0);
  if (w <= -180.0) w += 360.0;
  return w;
}

}  // namespace

void validateTorqueTrackingDef(const TorqueTrackingDef& def) {
  validateJointSensingDef(def.sensing);
  validateJointLoad(def.load);
  auto check = [](const char* field, double x, bool ok, const char* req) {
    if (!std::isfinite(x) || !ok) {
      throw std::invalid_argument(std::string("TorqueTrackingDef.") + field + ": must be " +
                                  req + ", got " + std::to_string(x));
    }
  };
  check("frequency", def.frequency, def.frequency > 0.0 && def.frequency < 0.5 * def.sensing.rate,
        "in (0, control rate / 2) Hz");
  check("amplitude", def.amplitude, def.amplitude > 0.0, "> 0 N m");
  check("offset", def.offset, true, "finite");
  check("settle_time", def.settle_time, def.settle_time >= 0.0, ">= 0 s");
  if (def.periods < 1) {
    throw std::invalid_argument("TorqueTrackingDef.periods: must be >= 1, got " +
                                std::to_string(def.periods));
  }
}

TorqueTrackingResult runTorqueTracking(const TorqueTrackingDef& def, const TorqueLoopDef& loop) {
  validateTorqueTrackingDef(def);
  validateTorqueLoopDef(loop);
  if (loop.effort_limit.size() != 1) {
    throw std::invalid_argument("runTorqueTracking: the loop must have exactly 1 joint, it has " +
                                std::to_string(loop.effort_limit.size()));
  }
  const double dt = 1.0 / def.sensing.rate;
  const double w = 2.0 * std::numbers::pi * def.frequency;
  const auto settle = static_cast<std::size_t>(std::ceil(def.settle_time / dt - 1e-9));
  const auto window =
      static_cast<std::size_t>(std::llround(def.periods / (def.frequency * dt)));
  const std::size_t total = settle + window;

  TorqueLoopState loop_state = makeTorqueLoopState(loop);
  JointSensingState sense = makeJointSensingState(def.sensing, 1);
  Eigen::VectorXd tau_des(1), q(1), qd(1);
  // start at rest, holding the sine's initial value (its offset)
  tau_des[0] = def.offset;
  resetTorqueLoop(loop, loop_state, tau_des);
  q.setZero();
  qd.setZero();

  TorqueTrackingResult out;
  out.time.reserve(total);
  out.desired.reserve(total);
  out.applied.reserve(total);
  for (std::size_t n = 0; n < total; ++n) {
    const double t = static_cast<double>(n) * dt;
    tau_des[0] = def.offset + def.amplitude * std::sin(w * t);
    senseJoints(def.sensing, sense, q, qd);
    stepTorqueLoop(loop, loop_state, tau_des, qd, sense.qdot, dt);
    const double tau = loop_state.tau_applied[0];
    out.time.push_back(t);
    out.desired.push_back(tau_des[0]);
    out.applied.push_back(tau);
    // the load, semi-implicit Euler with the tick-average torque (physics at the control rate)
    if (!def.load.locked) {
      qd[0] += dt * (tau - def.load.damping * qd[0] - def.load.stiffness * q[0]) / def.load.inertia;
      q[0] += dt * qd[0];
    }
  }
  out.window_begin = settle;
  out.nonfinite_inputs = loop_state.nonfinite_inputs;

  const double t0 = static_cast<double>(settle) * dt;
  const std::span<const double> des(out.desired.data() + settle, window);
  const std::span<const double> app(out.applied.data() + settle, window);
  const SineFit fit_des = fitSine(des, t0, dt, def.frequency);
  const SineFit fit_app = fitSine(app, t0, dt, def.frequency);
  out.amplitude_ratio = fit_app.amplitude / fit_des.amplitude;
  out.phase_lag_deg = wrapDeg((fit_des.phase - fit_app.phase) * kRadToDeg);
  double sq = 0.0;
  for (std::size_t k = 0; k < window; ++k) sq += (app[k] - des[k]) * (app[k] - des[k]);
  out.rms_error = std::sqrt(sq / static_cast<double>(window));

  const LiftedTorqueLoop lifted = liftTorqueLoop(loop, 0, def.sensing, def.load);
  out.analytic = torqueLoopResponse(lifted, def.frequency);
  out.analytic_ratio = std::abs(out.analytic);
  out.analytic_phase_lag_deg = wrapDeg(-std::arg(out.analytic) * kRadToDeg);
  out.analytic_rms_error = def.amplitude * std::abs(1.0 - out.analytic) / std::numbers::sqrt2;
  return out;
}

}  // namespace pushsim::control
