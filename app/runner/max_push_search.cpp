#include "app/runner/max_push_search.hpp"

#include "app/runner/interrupt.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <thread>

#include "app/runner/headless_run.hpp"
#include "control/controller/controller_registry.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"

namespace pushsim::app {
namespace {

// the convex hull of 2D points, counter-clockwise (Andrew's monotone chain)
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 1e-15) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 1e-15) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// the bottom-face corners of the collision boxes on the body of a sole frame, in world
void soleCorners(const control::Model& model, const control::Data& data, const std::string& frame,
                 std::vector<Eigen::Vector2d>& out) {
  const int body = model.frames[model.frameIndex(frame)].body;
  std::vector<Eigen::Vector3d> corners;
  for (const control::Geometry& g : model.collisions) {
    if (g.body != body || g.shape.type != control::Shape::Type::Box) continue;
    const Eigen::Isometry3d X_WG = data.X_WB[body] * g.X_BG;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d half = 0.5 * g.shape.size;
      const Eigen::Vector3d p_G((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(),
                                (c & 4 ? 1 : -1) * half.z());
      corners.push_back(X_WG * p_G);
    }
  }
  if (corners.empty()) {
    throw std::invalid_argument("maxpush: the foot of '" + frame +
                                "' has no collision box to take the support polygon from");
  }
  double z_min = corners.front().z();
  for (const Eigen::Vector3d& c : corners) z_min = std::min(z_min, c.z());
  for (const Eigen::Vector3d& c : corners) {
    if (c.z() < z_min + 1e-4) out.push_back(c.head<2>());
  }
}

std::vector<PushTrial> runTrials(const engine::Scenario& base, const MaxPushDef& def,
                                 const std::vector<double>& impulses, int threads) {
  std::vector<PushTrial> out(impulses.size());
  std::atomic<std::size_t> next{0};
  // a trial's exception reaches the caller as it was thrown, so that bad input (e.g. a
  // controller design that fails) is reported as bad input
  std::vector<std::exception_ptr> errors(impulses.size());
  auto work = [&] {
    for (std::size_t i = next++; i < impulses.size(); i = next++) {
      if (def.stop_on_interrupt && interruptSignal() != 0) {
        out[i].impulse = impulses[i];
        out[i].interrupted = true;
        continue;
      }
      try {
        out[i] = runPushTrial(base, def, impulses[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(impulses.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return out;
}

}  // namespace

engine::Scenario pushTrialScenario(const engine::Scenario& base, const MaxPushDef& def,
                                   double impulse) {
  engine::Scenario s = base;
  const std::string link = def.link.empty() ? base.world.trunk_frame : def.link;
  if (s.model->findFrame(link) < 0) {
    throw std::invalid_argument("maxpush: the robot has no link '" + link + "'");
  }
  if (!(def.duration > 0.0) || def.start < 0.0 || !(def.settle > 0.0)) {
    throw std::invalid_argument("maxpush: duration and settle must be > 0 and start >= 0");
  }
  engine::PushDef push;
  push.name = "maxpush";
  push.link = link;
  push.p_L = def.point_L;
  push.direction_W = def.direction_W.normalized();
  push.start = def.start;
  push.profile = engine::PushProfileType::Constant;
  push.force = impulse / def.duration;
  push.duration = def.duration;
  s.pushes = {push};
  s.duration = def.start + def.duration + def.settle;
  // a walk is judged after it ends: the run lasts until settle after the plan's last phase
  if (s.gait_timeline) s.duration = std::max(s.duration, s.gait_timeline->t_end + def.settle);
  s.fall.continue_after = 0.0;
  s.output.log = false;
  if (!def.controller.empty() && def.controller != s.controller.type) {
    const control::ControllerType* type = control::findControllerType(def.controller);
    if (type == nullptr) {
      throw std::invalid_argument("maxpush: unknown controller '" + def.controller +
                                  "' (available: " + control::controllerTypeNames() + ")");
    }
    // the scenario's tuning carries over where the keys mean the same
    s.controller.params = control::carryOverParams(type->params(), s.controller.params, s.model->nj);
    s.controller.type = def.controller;
  }
  return s;
}

PushTrial runPushTrial(const engine::Scenario& base, const MaxPushDef& def, double impulse) {
  SimLoop loop(pushTrialScenario(base, def, impulse));
  RunOptions options;
  options.stop_on_interrupt = def.stop_on_interrupt;
  const RunResult r = runHeadless(loop, options);
  // bad input in the scenario, not a push the robot failed to recover from
  if (r.status == RunStatus::EventFailed) throw std::invalid_argument(base.path + ": " + loop.eventFailure());
  PushTrial t;
  t.impulse = impulse;
  if (r.status == RunStatus::Interrupted) {
    t.interrupted = true;
    return t;
  }
  t.fell = r.fell || r.status == RunStatus::NumericalFailure;
  t.fall_time = r.fall_time;
  t.final_com_deviation = r.final_com_deviation;
  t.max_com_deviation = r.max_com_deviation;
  // a walk is recovered when it lands every planned step and does not fall; its CoM ends
  // wherever the plan does (walking in place: where it began)
  if (const std::optional<WalkingFigures> w = loop.walkingFigures()) {
    t.recovered = !t.fell && r.status == RunStatus::Completed && w->steps_landed == w->steps_planned;
  } else {
    t.recovered = !t.fell && r.status == RunStatus::Completed &&
                  r.final_com_deviation < def.com_tolerance;
  }
  return t;
}

void capturePointBound(const engine::Scenario& scenario, const Eigen::Vector3d& direction_W,
                       double& bound, double& distance) {
  const control::Model& model = *scenario.model;
  control::Data data(model);
  const Eigen::Vector3d p_WCom = control::centerOfMass(model, data, scenario.q0);
  control::forwardKinematics(model, data, scenario.q0);
  std::vector<Eigen::Vector2d> corners;
  if (scenario.left_support) soleCorners(model, data, scenario.world.left_sole_frame, corners);
  if (scenario.right_support) soleCorners(model, data, scenario.world.right_sole_frame, corners);
  const std::vector<Eigen::Vector2d> hull = convexHull(corners);
  const Eigen::Vector2d c = p_WCom.head<2>();
  const Eigen::Vector2d d = direction_W.head<2>().normalized();
  // the ray c + t d leaves the hull where it crosses the first edge it points out of
  distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i];
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - a;
    const Eigen::Vector2d n(e.y(), -e.x());  // outward for a counter-clockwise hull
    const double nd = n.dot(d);
    if (nd > 1e-12) distance = std::min(distance, n.dot(a - c) / nd);
  }
  if (!std::isfinite(distance) || distance < 0.0) distance = 0.0;
  const double g = scenario.world.gravity_W.norm();
  const double z_c = p_WCom.z();
  bound = data.mass * std::sqrt(g / z_c) * distance;
}

MaxPushResult findMaxPush(const engine::Scenario& scenario, const MaxPushDef& def) {
  // an infinite time never ends a trial; NaN compares false everywhere
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("maxpush: ") + what);
  };
  require(std::isfinite(def.duration) && def.duration > 0.0, "--duration must be finite and > 0 [s]");
  require(std::isfinite(def.start) && def.start >= 0.0, "--start must be finite and >= 0 [s]");
  require(std::isfinite(def.settle) && def.settle > 0.0, "--settle must be finite and > 0 [s]");
  require(std::isfinite(def.com_tolerance) && def.com_tolerance > 0.0, "--com-tolerance must be finite and > 0 [m]");
  require(std::isfinite(def.max_impulse) && def.max_impulse > 0.0, "--max-impulse must be finite and > 0 [N s]");
  require(std::isfinite(def.tolerance) && def.tolerance > 0.0, "--tolerance must be finite and > 0 [N s]");
  // check the set-up once before starting threads
  pushTrialScenario(scenario, def, 0.0);
  const int threads = def.threads > 0 ? def.threads
                                      : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  MaxPushResult out;
  capturePointBound(scenario, def.direction_W, out.capture_point_bound, out.support_distance);

  // round 0: standing still (J = 0) and `scan` (default: `threads`) impulses up to the maximum
  require(def.scan >= 0, "--scan must be >= 0");
  const int first = def.scan > 0 ? def.scan : threads;
  std::vector<double> impulses = {0.0};
  for (int k = 1; k <= first; ++k) impulses.push_back(def.max_impulse * k / first);
  double lo = 0.0, hi = def.max_impulse;
  bool zero_failed = false;
  while (true) {
    const std::vector<PushTrial> round = runTrials(scenario, def, impulses, threads);
    for (const PushTrial& t : round) {
      if (!t.interrupted) out.trials.push_back(t);
    }
    if (def.stop_on_interrupt && interruptSignal() != 0) out.interrupt_signal = interruptSignal();
    // the bracket: the smallest failure, and the largest success below it
    std::vector<PushTrial> all = out.trials;
    std::sort(all.begin(), all.end(),
              [](const PushTrial& a, const PushTrial& b) { return a.impulse < b.impulse; });
    hi = def.max_impulse;
    out.bracketed = false;
    for (const PushTrial& t : all) {
      if (!t.recovered) {
        hi = t.impulse;
        out.bracketed = true;
        break;
      }
    }
    lo = 0.0;
    for (const PushTrial& t : all) {
      if (t.recovered && t.impulse < hi) lo = std::max(lo, t.impulse);
    }
    zero_failed = out.bracketed && hi == 0.0;
    if (out.interrupt_signal != 0 || zero_failed || !out.bracketed || hi - lo <= def.tolerance) break;
    impulses.clear();
    for (int k = 1; k <= threads; ++k) impulses.push_back(lo + (hi - lo) * k / (threads + 1));
  }
  out.recovered = zero_failed ? 0.0 : lo;
  out.failed = hi;
  return out;
}

}  // namespace pushsim::app
