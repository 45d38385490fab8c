#include "control/walking/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

// the largest w = v t_d / h for which the descent never rises (header)
constexpr double kMaxDescentRatio = 2.5;

void require(bool ok, const char* field, const char* range, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("SwingDef.") + field + " must be " + range +
                                ", got " + std::to_string(value));
  }
}

// a value and its first two derivatives with respect to the normalized time
struct Poly {
  double f, df, ddf;
};

// quintic smoothstep: 0 -> 1 with zero first and second derivatives at both ends
Poly smoothstep(double u) {
  const double u2 = u * u, u3 = u2 * u;
  return {u3 * (10.0 + u * (-15.0 + 6.0 * u)), u2 * (30.0 + u * (-60.0 + 30.0 * u)),
          u * (60.0 + u * (-180.0 + 120.0 * u))};
}

// q = u^3 (1 - u)(4 - 3u) = 4u^3 - 7u^4 + 3u^5: q, q', q'' vanish at 0, q(1) = 0, q'(1) = -1,
// q''(1) = 0; adds the touchdown velocity to the descent without moving its ends
Poly touchdownRamp(double u) {
  const double u2 = u * u, u3 = u2 * u;
  return {u3 * (4.0 + u * (-7.0 + 3.0 * u)), u2 * (12.0 + u * (-28.0 + 15.0 * u)),
          u * (24.0 + u * (-84.0 + 60.0 * u))};
}

struct Vertical {
  double z, dz, ddz;
  SwingStage stage;
};

Vertical vertical(const SwingDef& def, const SwingTiming& timing, double t) {
  const double h = def.lift_height, v = def.touchdown_velocity, T = timing.duration;
  if (t < timing.t_apex) {
    const double ta = timing.t_apex;
    const Poly s = smoothstep(std::max(t, 0.0) / ta);
    return {h * s.f, h * s.df / ta, h * s.ddf / (ta * ta), SwingStage::Rise};
  }
  if (t < T) {
    const double td = T - timing.t_apex;
    // td <= 2.5 h / v, so w <= 2.5 but for rounding
    const double w = std::min(v * td / h, kMaxDescentRatio);
    const double u = (t - timing.t_apex) / td;
    const Poly s = smoothstep(u), q = touchdownRamp(u);
    return {h * (1.0 - s.f + w * q.f), h * (-s.df + w * q.df) / td,
            h * (-s.ddf + w * q.ddf) / (td * td), SwingStage::Descent};
  }
  if (t < timing.t_stop) return {-v * (t - T), -v, 0.0, SwingStage::Overrun};
  // without a touchdown velocity there is no overrun: the reference holds on the ground
  return {v > 0.0 ? -def.max_depth : 0.0, 0.0, 0.0, SwingStage::Hold};
}

}  // namespace

SwingDef defaultSwingDef() { return SwingDef{}; }

void validateSwingDef(const SwingDef& def) {
  require(std::isfinite(def.lift_height) && def.lift_height > 0.0, "lift_height",
          "finite and > 0 [m]", def.lift_height);
  require(std::isfinite(def.touchdown_velocity) && def.touchdown_velocity >= 0.0,
          "touchdown_velocity", "finite and >= 0 [m/s]", def.touchdown_velocity);
  require(std::isfinite(def.horizontal_begin) && def.horizontal_begin >= 0.0 &&
              def.horizontal_begin < 1.0,
          "horizontal_begin", "in [0, 1) [-]", def.horizontal_begin);
  require(std::isfinite(def.horizontal_end) && def.horizontal_end > def.horizontal_begin &&
              def.horizontal_end <= 1.0,
          "horizontal_end", "in (horizontal_begin, 1] [-]", def.horizontal_end);
  require(std::isfinite(def.max_depth) && def.max_depth >= 0.0, "max_depth",
          "finite and >= 0 [m]", def.max_depth);
}

const char* toString(SwingStage stage) {
  switch (stage) {
    case SwingStage::Rise: return "rise";
    case SwingStage::Descent: return "descent";
    case SwingStage::Overrun: return "overrun";
    case SwingStage::Hold: return "hold";
  }
  return "?";
}

SwingTiming swingTiming(const SwingDef& def, double T) {
  if (!std::isfinite(T) || T <= 0.0) {
    throw std::invalid_argument("swingTiming: the swing duration must be finite and > 0 [s], got " +
                                std::to_string(T));
  }
  const double v = def.touchdown_velocity;
  // a descent longer than 2.5 h / v would bulge above the apex to reach -v at T
  double t_descent = 0.5 * T;
  if (v > 0.0) t_descent = std::min(t_descent, kMaxDescentRatio * def.lift_height / v);
  SwingTiming timing;
  timing.duration = T;
  timing.t_apex = T - t_descent;
  timing.t_horizontal_begin = def.horizontal_begin * T;
  timing.t_horizontal_end = def.horizontal_end * T;
  timing.t_stop = v > 0.0 ? T + def.max_depth / v : T;
  return timing;
}

SwingReference swingReference(const SwingDef& def, const SolePose2& from, const SolePose2& to,
                              double T, double t) {
  const SwingTiming timing = swingTiming(def, T);
  SwingReference ref;

  // horizontal position and yaw share one quintic over their window; outside it the pose is
  // exactly an end pose, so the foot lands on the target bit for bit
  const double t0 = timing.t_horizontal_begin, t1 = timing.t_horizontal_end;
  const double yaw_from = wrapAngle(from.yaw);
  const double turn = wrapAngle(to.yaw - from.yaw);
  if (t <= t0) {
    ref.p_W.head<2>() = from.p_W;
    ref.yaw = yaw_from;
  } else if (t >= t1) {
    ref.p_W.head<2>() = to.p_W;
    ref.yaw = wrapAngle(to.yaw);
  } else {
    const double D = t1 - t0;
    const Poly s = smoothstep((t - t0) / D);
    const Eigen::Vector2d step = to.p_W - from.p_W;
    ref.p_W.head<2>() = from.p_W + s.f * step;
    ref.v_W.head<2>() = (s.df / D) * step;
    ref.a_W.head<2>() = (s.ddf / (D * D)) * step;
    ref.yaw = wrapAngle(yaw_from + s.f * turn);
    ref.yaw_rate = s.df / D * turn;
    ref.yaw_acc = s.ddf / (D * D) * turn;
  }

  const Vertical z = vertical(def, timing, t);
  ref.p_W.z() = z.z;
  ref.v_W.z() = z.dz;
  ref.a_W.z() = z.ddz;
  ref.stage = z.stage;
  return ref;
}

}  // namespace pushsim::control
