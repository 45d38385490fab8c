#include "engine/world/push.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pushsim::engine {
namespace {

[[noreturn]] void invalid(const PushDef& push, const std::string& msg) {
  throw std::invalid_argument("push '" + push.name + "': " + msg);
}

// integral of the piecewise-linear recorded force from the push start to time s
Eigen::Vector3d recordedIntegral(const RecordedProfile& r, double s) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  if (r.t.empty() || s <= r.t.front()) return sum;
  for (std::size_t i = 0; i + 1 < r.t.size(); ++i) {
    const double a = r.t[i];
    const double b = r.t[i + 1];
    if (s <= a) break;
    const double e = std::min(s, b);
    // force at e by linear interpolation; trapezoid over [a, e]
    const double w = (e - a) / (b - a);
    const Eigen::Vector3d f_e = (1.0 - w) * r.f_W[i] + w * r.f_W[i + 1];
    sum += 0.5 * (e - a) * (r.f_W[i] + f_e);
  }
  return sum;
}

// integral of the push force from -inf to absolute time t
Eigen::Vector3d integralUpTo(const PushDef& push, double t) {
  const double s = t - push.start;
  if (s <= 0.0) return Eigen::Vector3d::Zero();
  switch (push.profile) {
    case PushProfileType::Constant:
      return push.force * std::min(s, push.duration) * push.direction_W;
    case PushProfileType::HalfSine: {
      const double T = push.duration;
      const double u = std::min(s, T);
      return push.force * T / std::numbers::pi * (1.0 - std::cos(std::numbers::pi * u / T)) *
             push.direction_W;
    }
    case PushProfileType::Recorded:
      return push.scale * recordedIntegral(push.recorded, s);
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

void validatePushDef(const PushDef& push) {
  if (push.link.empty()) invalid(push, "needs a link");
  if (!push.p_L.allFinite()) invalid(push, "point must be finite [m]");
  if (!std::isfinite(push.start) || push.start < 0.0) invalid(push, "start must be >= 0 [s]");
  if (push.profile == PushProfileType::Recorded) {
    const RecordedProfile& r = push.recorded;
    if (r.t.size() < 2 || r.f_W.size() != r.t.size()) {
      invalid(push, "recorded profile '" + r.source + "' needs at least two samples");
    }
    if (!r.p_L.empty() && r.p_L.size() != r.t.size()) {
      invalid(push, "recorded profile '" + r.source + "': points and forces differ in count");
    }
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      if (!std::isfinite(r.t[i]) || !r.f_W[i].allFinite() ||
          (!r.p_L.empty() && !r.p_L[i].allFinite())) {
        invalid(push, "recorded profile '" + r.source + "': non-finite value in sample " +
                          std::to_string(i + 1));
      }
      if (i > 0 && !(r.t[i] > r.t[i - 1])) {
        invalid(push, "recorded profile '" + r.source + "': time must increase (sample " +
                          std::to_string(i + 1) + ")");
      }
    }
    if (r.t.front() < 0.0) {
      invalid(push, "recorded profile '" + r.source + "': time is relative to the push start "
                    "and must be >= 0");
    }
    if (!std::isfinite(push.scale) || push.scale < 0.0) invalid(push, "scale must be >= 0");
    return;
  }
  if (!push.direction_W.allFinite() || std::abs(push.direction_W.norm() - 1.0) > 1e-9) {
    invalid(push, "direction must be a unit vector");
  }
  if (!std::isfinite(push.force) || push.force < 0.0) invalid(push, "force must be >= 0 [N]");
  if (!std::isfinite(push.duration) || push.duration <= 0.0) {
    invalid(push, "duration must be > 0 [s]");
  }
}

Eigen::Vector3d meanPushForce(const PushDef& push, double t0, double t1) {
  if (t1 <= push.start || t0 >= pushEnd(push)) return Eigen::Vector3d::Zero();
  return (integralUpTo(push, t1) - integralUpTo(push, t0)) / (t1 - t0);
}

Eigen::Vector3d pushPoint(const PushDef& push, double t) {
  const RecordedProfile& r = push.recorded;
  if (push.profile != PushProfileType::Recorded || r.p_L.empty()) return push.p_L;
  const double s = t - push.start;
  if (s <= r.t.front()) return r.p_L.front();
  if (s >= r.t.back()) return r.p_L.back();
  const auto it = std::upper_bound(r.t.begin(), r.t.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - r.t.begin()) - 1;
  const double w = (s - r.t[i]) / (r.t[i + 1] - r.t[i]);
  return (1.0 - w) * r.p_L[i] + w * r.p_L[i + 1];
}

Eigen::Vector3d totalImpulse(const PushDef& push) { return integralUpTo(push, pushEnd(push)); }

double pushEnd(const PushDef& push) {
  if (push.profile == PushProfileType::Recorded) return push.start + push.recorded.t.back();
  return push.start + push.duration;
}

double peakForce(const PushDef& push) {
  if (push.profile != PushProfileType::Recorded) return push.force;
  double peak = 0.0;
  for (const Eigen::Vector3d& f : push.recorded.f_W) peak = std::max(peak, f.norm());
  return push.scale * peak;
}

}  // namespace pushsim::engine
