#include "engine/world/random_pushes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "control/random/splitmix64.hpp"

namespace pushsim::engine {
namespace {

class Draws {
 public:
  explicit Draws(std::uint64_t seed) : state_(seed) {}
  double uniform() { return control::unitInterval(control::splitMix64(state_)); }  // [0, 1)
  double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::size_t index(std::size_t n) {
    const std::size_t i = static_cast<std::size_t>(uniform() * static_cast<double>(n));
    return i < n ? i : n - 1;
  }

 private:
  std::uint64_t state_;
};

void check(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("RandomPushesDef.") + field + ": " + what);
}

Eigen::Vector3d drawDirection(const RandomPushesDef& def, Draws& draws) {
  if (!def.directions.empty()) return def.directions[draws.index(def.directions.size())].normalized();
  const double pi = 3.14159265358979323846;
  if (def.cone_axis_W.norm() > 0.0) {
    // uniform over the cap: cos(theta) uniform in [cos(half angle), 1]
    const Eigen::Vector3d a = def.cone_axis_W.normalized();
    const Eigen::Vector3d u = a.unitOrthogonal();
    const Eigen::Vector3d v = a.cross(u);
    const double c = draws.between(std::cos(def.cone_half_angle), 1.0);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const double phi = draws.between(0.0, 2.0 * pi);
    return (c * a + s * (std::cos(phi) * u + std::sin(phi) * v)).normalized();
  }
  const double phi = draws.between(0.0, 2.0 * pi);
  return Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
}

}  // namespace

void validateRandomPushesDef(const RandomPushesDef& def) {
  check(std::isfinite(def.force_min) && def.force_min >= 0.0, "force_min", "must be finite and >= 0 [N]");
  check(std::isfinite(def.force_max) && def.force_max >= def.force_min, "force_max", "must be finite and >= force_min");
  check(std::isfinite(def.duration_min) && def.duration_min > 0.0, "duration_min", "must be finite and > 0 [s]");
  check(std::isfinite(def.duration_max) && def.duration_max >= def.duration_min, "duration_max",
        "must be finite and >= duration_min");
  check(std::isfinite(def.interval_min) && def.interval_min >= 0.0, "interval_min", "must be finite and >= 0 [s]");
  check(std::isfinite(def.interval_max) && def.interval_max >= def.interval_min && def.interval_max > 0.0,
        "interval_max", "must be finite, > 0 and >= interval_min");
  check(std::isfinite(def.start) && def.start >= 0.0, "start", "must be finite and >= 0 [s]");
  check(def.end > def.start, "end", "must be after start");
  for (const Eigen::Vector3d& d : def.directions) {
    check(d.allFinite() && d.norm() > 1e-9, "directions", "every direction must be finite and non-zero");
  }
  check(def.cone_axis_W.allFinite(), "cone_axis_W", "must be finite");
  check(std::isfinite(def.cone_half_angle) && def.cone_half_angle >= 0.0 && def.cone_half_angle <= 3.14159265358979323846,
        "cone_half_angle", "must be in [0, pi] [rad]");
  check(!def.links.empty(), "links", "at least one link");
  check(def.p_L.allFinite(), "p_L", "must be finite");
}

std::vector<PushDef> generateRandomPushes(const RandomPushesDef& def) {
  validateRandomPushesDef(def);
  Draws draws(def.seed);
  std::vector<PushDef> out;
  double t = def.start + draws.between(def.interval_min, def.interval_max);
  while (t < def.end) {
    if (out.size() >= def.max_pushes) {
      throw std::invalid_argument("RandomPushesDef: more than " + std::to_string(def.max_pushes) +
                                  " pushes before the end; lengthen the interval or shorten the time");
    }
    PushDef p;
    p.name = "random" + std::to_string(out.size());
    p.link = def.links[draws.index(def.links.size())];
    p.p_L = def.p_L;
    p.profile = PushProfileType::Constant;
    p.start = t;
    p.force = draws.between(def.force_min, def.force_max);
    p.duration = draws.between(def.duration_min, def.duration_max);
    p.direction_W = drawDirection(def, draws);
    out.push_back(p);
    t += p.duration + draws.between(def.interval_min, def.interval_max);
  }
  return out;
}

}  // namespace pushsim::engine
