#include "control/actuator/torque_loop_response.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace pushsim::control {
namespace {

// state layout of the lifted model, one joint
struct Layout {
  int d;  // delay steps
  int tau() const { return 0; }
  int integral() const { return 1; }
  int tau_prev() const { return 2; }
  int delay(int j) const { return 3 + j; }  // j = 0: newest (u one step ago)
  int acc() const { return 3 + d; }         // integral of the applied torque in the tick
  int q() const { return 4 + d; }
  int qd() const { return 5 + d; }
  int q_prev() const { return 6 + d; }      // previous position sample (finite difference)
  int f1() const { return 7 + d; }          // velocity filter states
  int f2() const { return 8 + d; }
  int qd_meas() const { return 9 + d; }     // sensed velocity, held over the tick
  int size() const { return 10 + d; }
};

Eigen::MatrixXd senseMap(const Layout& L, const JointSensingDef& s) {
  const int nx = L.size();
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(nx, nx);
  Eigen::RowVectorXd raw = Eigen::RowVectorXd::Zero(nx);
  if (s.velocity_source == VelocitySource::FiniteDifference) {
    raw(L.q()) = s.rate;
    raw(L.q_prev()) = -s.rate;
    M.row(L.q_prev()).setZero();
    M(L.q_prev(), L.q()) = 1.0;
  } else {
    raw(L.qd()) = 1.0;
    M.row(L.q_prev()).setZero();  // unused: zero rows keep unused states out of A's spectrum
  }
  Eigen::RowVectorXd meas = raw;
  if (s.filter_velocity) {
    const BiquadCoeffs c = designButterworthLowpass2(s.cutoff, s.rate);
    Eigen::RowVectorXd e_f1 = Eigen::RowVectorXd::Unit(nx, L.f1());
    Eigen::RowVectorXd e_f2 = Eigen::RowVectorXd::Unit(nx, L.f2());
    meas = c.b0 * raw + e_f1;
    M.row(L.f1()) = c.b1 * raw - c.a1 * meas + e_f2;
    M.row(L.f2()) = c.b2 * raw - c.a2 * meas;
  } else {
    M.row(L.f1()).setZero();
    M.row(L.f2()).setZero();
  }
  M.row(L.qd_meas()) = meas;
  M.row(L.acc()).setZero();  // the tick average starts afresh
  return M;
}

void innerMap(const Layout& L, const TorqueLoopDef& loop, int i, Eigen::MatrixXd& M,
              Eigen::VectorXd& G) {
  const int nx = L.size();
  const double h = 1.0 / loop.inner_rate;
  const double ta = loop.time_constant[i];
  const double a = ta > 0.0 ? std::exp(-h / ta) : 0.0;
  const double hw = h - ta * (1.0 - a);
  const double kp = loop.kp[i], ki = loop.ki[i], kd = loop.kd[i];

  // u = k_ff r + kp (r - tau) + ki (I + h (r - tau)) - kd (tau - tau_prev) / h + k_vc qd_meas
  Eigen::RowVectorXd u = Eigen::RowVectorXd::Zero(nx);
  u(L.tau()) = -kp - ki * h - kd / h;
  u(L.integral()) = ki;
  u(L.tau_prev()) = kd / h;
  u(L.qd_meas()) = loop.k_vc[i];
  const double u_r = loop.k_ff[i] + kp + ki * h;

  // valve input: the command d steps old
  Eigen::RowVectorXd v = u;
  double v_r = u_r;
  if (L.d > 0) {
    v = Eigen::RowVectorXd::Unit(nx, L.delay(L.d - 1));
    v_r = 0.0;
  }
  Eigen::RowVectorXd target = v;
  target(L.qd()) -= loop.piston_gain[i];

  M = Eigen::MatrixXd::Identity(nx, nx);
  G = Eigen::VectorXd::Zero(nx);
  M.row(L.tau()) = (1.0 - a) * target;
  M(L.tau(), L.tau()) += a;
  G(L.tau()) = (1.0 - a) * v_r;
  M.row(L.acc()) = hw * target;
  M(L.acc(), L.acc()) += 1.0;
  M(L.acc(), L.tau()) += h - hw;
  G(L.acc()) = hw * v_r;
  M.row(L.tau_prev()) = Eigen::RowVectorXd::Unit(nx, L.tau());
  if (ki > 0.0) {
    M(L.integral(), L.tau()) = -h;
    G(L.integral()) = h;
  } else {
    M.row(L.integral()).setZero();  // an integral that is never used
  }
  for (int j = L.d - 1; j >= 1; --j) M.row(L.delay(j)) = Eigen::RowVectorXd::Unit(nx, L.delay(j - 1));
  if (L.d > 0) {
    M.row(L.delay(0)) = u;
    G(L.delay(0)) = u_r;
  }
}

Eigen::MatrixXd physicsMap(const Layout& L, const JointLoad& load, double T) {
  const int nx = L.size();
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(nx, nx);
  if (load.locked) {
    M.row(L.q()).setZero();
    M.row(L.qd()).setZero();
    return M;
  }
  // semi-implicit Euler with the tick-average torque acc / T:
  // qd' = qd + T (acc / T - c qd - k q) / J,  q' = q + T qd'
  Eigen::RowVectorXd qd_next = Eigen::RowVectorXd::Unit(nx, L.qd());
  qd_next(L.acc()) += 1.0 / load.inertia;
  qd_next(L.qd()) -= T * load.damping / load.inertia;
  qd_next(L.q()) -= T * load.stiffness / load.inertia;
  M.row(L.qd()) = qd_next;
  M.row(L.q()) = Eigen::RowVectorXd::Unit(nx, L.q()) + T * qd_next;
  return M;
}

// In^N and sum_{m < N} In^m G over the N inner steps of a tick: the held input enters at
// every inner step
void innerStepsOfATick(const Layout& L, const TorqueLoopDef& loop, int joint, int steps,
                       Eigen::MatrixXd& power, Eigen::VectorXd& forced) {
  const int nx = L.size();
  Eigen::MatrixXd In;
  Eigen::VectorXd G;
  innerMap(L, loop, joint, In, G);
  power = Eigen::MatrixXd::Identity(nx, nx);
  forced = Eigen::VectorXd::Zero(nx);
  for (int m = 0; m < steps; ++m) {
    forced = In * forced + G;
    power = In * power;
  }
}

// inner steps per control tick; throws unless a whole number
int innerStepsPerTick(const TorqueLoopDef& loop, double control_rate, const char* who) {
  const double ratio = loop.inner_rate / control_rate;
  const int steps = static_cast<int>(std::lround(ratio));
  if (!(control_rate > 0.0) || steps < 1 || std::abs(ratio - steps) > 1e-9 * ratio) {
    throw std::invalid_argument(std::string(who) + ": inner_rate (" +
                                std::to_string(loop.inner_rate) +
                                " Hz) must be a whole multiple of the sensing rate (" +
                                std::to_string(control_rate) + " Hz)");
  }
  return steps;
}

void checkJoint(const TorqueLoopDef& loop, int joint, const char* who) {
  if (joint < 0 || joint >= loop.effort_limit.size()) {
    throw std::invalid_argument(std::string(who) + ": joint " + std::to_string(joint) +
                                " out of range [0, " + std::to_string(loop.effort_limit.size()) +
                                ")");
  }
}

}  // namespace

void validateJointLoad(const JointLoad& load) {
  if (load.locked) return;
  auto check = [](const char* field, double x, bool ok, const char* req) {
    if (!std::isfinite(x) || !ok) {
      throw std::invalid_argument(std::string("JointLoad.") + field + ": must be " + req +
                                  ", got " + std::to_string(x));
    }
  };
  check("inertia", load.inertia, load.inertia > 0.0, "> 0 kg m^2");
  check("damping", load.damping, load.damping >= 0.0, ">= 0 N m s/rad");
  check("stiffness", load.stiffness, load.stiffness >= 0.0, ">= 0 N m/rad");
}

LiftedTorqueLoop liftTorqueLoop(const TorqueLoopDef& loop, int joint,
                                const JointSensingDef& sensing, const JointLoad& load) {
  validateTorqueLoopDef(loop);
  validateJointSensingDef(sensing);
  validateJointLoad(load);
  checkJoint(loop, joint, "liftTorqueLoop");
  LiftedTorqueLoop out;
  out.period = 1.0 / sensing.rate;
  if (loop.source == TorqueSource::Ideal) {
    out.A = Eigen::MatrixXd::Zero(1, 1);
    out.B = Eigen::VectorXd::Zero(1);
    out.C = Eigen::RowVectorXd::Zero(1);
    out.D = 1.0;
    return out;
  }
  const Layout L{loop.delay_steps};
  Eigen::MatrixXd power;
  Eigen::VectorXd forced;
  innerStepsOfATick(L, loop, joint, innerStepsPerTick(loop, sensing.rate, "liftTorqueLoop"),
                    power, forced);
  const Eigen::MatrixXd tick = power * senseMap(L, sensing);
  const Eigen::MatrixXd phys = physicsMap(L, load, out.period);
  out.A = phys * tick;
  out.B = phys * forced;
  out.C = tick.row(L.acc()) / out.period;
  out.D = forced(L.acc()) / out.period;
  return out;
}

TorqueLoopTickMap torqueLoopTickMap(const TorqueLoopDef& loop, int joint, double control_rate) {
  validateTorqueLoopDef(loop);
  checkJoint(loop, joint, "torqueLoopTickMap");
  TorqueLoopTickMap out;
  if (loop.source == TorqueSource::Ideal) {
    out.A.resize(0, 0);
    out.B_r.resize(0);
    out.B_v.resize(0);
    out.B_m.resize(0);
    out.C.resize(0);
    return out;
  }
  // the lifted layout, with q, qd, qd_meas held: the inner map leaves their rows alone
  const Layout L{loop.delay_steps};
  Eigen::MatrixXd power;
  Eigen::VectorXd forced;
  innerStepsOfATick(L, loop, joint, innerStepsPerTick(loop, control_rate, "torqueLoopTickMap"),
                    power, forced);
  // the loop's own states: tau, integral, tau_prev and the delay line, rows 0 .. 3 + d
  const int ns = 3 + L.d;
  const double T = 1.0 / control_rate;
  out.A = power.topLeftCorner(ns, ns);
  out.B_r = forced.head(ns);
  out.B_v = power.col(L.qd()).head(ns);
  out.B_m = power.col(L.qd_meas()).head(ns);
  out.C = power.row(L.acc()).head(ns) / T;  // the tick's integral starts at 0
  out.D_r = forced(L.acc()) / T;
  out.D_v = power(L.acc(), L.qd()) / T;
  out.D_m = power(L.acc(), L.qd_meas()) / T;
  return out;
}

std::complex<double> torqueLoopResponse(const LiftedTorqueLoop& lifted, double freq_hz) {
  const double nyquist = 0.5 / lifted.period;
  if (!std::isfinite(freq_hz) || freq_hz < 0.0 || freq_hz >= nyquist) {
    throw std::invalid_argument("torqueLoopResponse: frequency must lie in [0, " +
                                std::to_string(nyquist) + ") Hz, got " + std::to_string(freq_hz));
  }
  const std::complex<double> z = std::polar(1.0, 2.0 * std::numbers::pi * freq_hz * lifted.period);
  const Eigen::Index nx = lifted.A.rows();
  const Eigen::MatrixXcd zi_a = z * Eigen::MatrixXcd::Identity(nx, nx) - lifted.A.cast<std::complex<double>>();
  const Eigen::VectorXcd x = zi_a.partialPivLu().solve(lifted.B.cast<std::complex<double>>());
  return (lifted.C.cast<std::complex<double>>() * x)(0) + lifted.D;
}

double spectralRadius(const LiftedTorqueLoop& lifted) {
  const Eigen::VectorXcd ev = lifted.A.eigenvalues();
  return ev.cwiseAbs().maxCoeff();
}

double bandwidthHz(const LiftedTorqueLoop& lifted) {
  const double nyquist = 0.5 / lifted.period;
  const double level = std::sqrt(0.5);
  // scan for the first crossing, then bisect it
  const double step = nyquist / 2000.0;
  double lo = 0.0;
  for (int k = 1; k < 2000; ++k) {
    const double f = k * step;
    if (std::abs(torqueLoopResponse(lifted, f)) < level) {
      double hi = f;
      while (hi - lo > 1e-6) {
        const double mid = 0.5 * (lo + hi);
        (std::abs(torqueLoopResponse(lifted, mid)) < level ? hi : lo) = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = f;
  }
  return nyquist;
}

}  // namespace pushsim::control
