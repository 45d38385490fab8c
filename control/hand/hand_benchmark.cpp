#include "control/hand/hand_benchmark.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "control/hand/force_qp1.hpp"
#include "control/hand/force_qp2.hpp"
#include "control/hand/force_qp2_exact.hpp"
#include "control/hand/zmp_shift.hpp"
#include "control/random/splitmix64.hpp"

namespace pushsim::control {

namespace {

constexpr std::int64_t kBlock = 4096;
constexpr double kTwoPi = 6.283185307179586;

// SplitMix64 (control/random/splitmix64.hpp) as a counter-based generator, one stream per key
std::uint64_t mix64(std::uint64_t z) { return splitMix64(z); }

class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t stream, std::uint64_t index)
      : state_(mix64(mix64(seed ^ (0xA0761D6478BD642Full * (stream + 1))) ^ index)) {}
  double uniform() { return unitInterval(splitMix64(state_)); }  // in [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

constexpr std::uint64_t kPoolStream = 1;
constexpr std::uint64_t kCaseStream = 2;

struct PoolEntry {
  Eigen::Matrix3d R_CW;
  Eigen::Vector2d a_WCom_xy;
};

// any unit vector orthogonal to the unit vector n
Eigen::Vector3d orthogonalUnit(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(helper).normalized();
}

PoolEntry drawPoolEntry(const HandBenchmarkDef& def, std::int64_t j) {
  Stream rng(def.seed, kPoolStream, static_cast<std::uint64_t>(j));
  // normal uniform in area on the cap: cos(theta) uniform in [cos(max_tilt), 1]
  const Eigen::Vector3d n0 = def.nominal_normal.normalized();
  const Eigen::Vector3d e1 = orthogonalUnit(n0);
  const Eigen::Vector3d e2 = n0.cross(e1);
  const double cos_t = 1.0 - rng.uniform() * (1.0 - std::cos(def.normal_max_tilt));
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const double phi = kTwoPi * rng.uniform();
  const Eigen::Vector3d n =
      (sin_t * std::cos(phi) * e1 + sin_t * std::sin(phi) * e2 + cos_t * n0).normalized();
  const double psi = kTwoPi * rng.uniform();
  const Eigen::Vector3d t0 = orthogonalUnit(n);
  const Eigen::Vector3d b = std::cos(psi) * t0 + std::sin(psi) * n.cross(t0);
  const Eigen::Vector3d t = n.cross(b);
  PoolEntry e;
  e.R_CW.row(0) = b.transpose();
  e.R_CW.row(1) = t.transpose();
  e.R_CW.row(2) = n.transpose();
  e.a_WCom_xy.x() = rng.uniform(-def.acc_max, def.acc_max);
  e.a_WCom_xy.y() = rng.uniform(-def.acc_max, def.acc_max);
  return e;
}

struct Accum {
  std::int64_t ok[3] = {0, 0, 0};  // qp1, qp2, qp2_exact
  double force_sum[3] = {0.0, 0.0, 0.0};
  double force_max[3] = {0.0, 0.0, 0.0};
  double gap_sum = 0.0;
  double gap_max = 0.0;
  double pyramid_max = 0.0;
  double zmp_max = 0.0;
  double exact_zmp_max = 0.0;
  double slack_box_max = 0.0;
  std::int64_t gap_cases = 0;
  std::int64_t failures = 0;
  std::int64_t ordering = 0;

  void add(const Accum& o) {
    for (int q = 0; q < 3; ++q) {
      ok[q] += o.ok[q];
      force_sum[q] += o.force_sum[q];
      force_max[q] = std::max(force_max[q], o.force_max[q]);
    }
    gap_sum += o.gap_sum;
    gap_max = std::max(gap_max, o.gap_max);
    pyramid_max = std::max(pyramid_max, o.pyramid_max);
    zmp_max = std::max(zmp_max, o.zmp_max);
    exact_zmp_max = std::max(exact_zmp_max, o.exact_zmp_max);
    slack_box_max = std::max(slack_box_max, o.slack_box_max);
    gap_cases += o.gap_cases;
    failures += o.failures;
    ordering += o.ordering;
  }
};

void countForce(Accum& acc, int q, const HandForce& f) {
  const double norm = f.f_W.norm();
  ++acc.ok[q];
  acc.force_sum[q] += norm;
  acc.force_max[q] = std::max(acc.force_max[q], norm);
}

// the per-thread solver state
struct Worker {
  Qp2Workspace qp2 = makeQp2Workspace();
  Qp2ExactWorkspace qp2_exact = makeQp2ExactWorkspace();
};

void runCase(const HandBenchmarkDef& def, const std::vector<PoolEntry>& pool, std::int64_t i,
             Worker& w, Accum& acc) {
  const PoolEntry& e = pool[static_cast<std::size_t>(i % def.pool_size)];
  Stream rng(def.seed, kCaseStream, static_cast<std::uint64_t>(i));
  ContactCandidate contact;
  contact.p_WC = def.p_WC;
  contact.R_CW = e.R_CW;
  contact.mu = rng.uniform(def.mu_min, def.mu_max);
  contact.fn_max = def.fn_max;
  ComState com;
  com.p_WCom = def.p_WCom;
  com.a_WCom_xy = e.a_WCom_xy;
  Eigen::Vector2d dZ;
  dZ.x() = rng.uniform(-def.dz_max.x(), def.dz_max.x());
  dZ.y() = rng.uniform(-def.dz_max.y(), def.dz_max.y());
  SlackBox box;
  box.lo.setConstant(-def.slack_max);
  box.hi.setConstant(def.slack_max);

  const HandForce q1 = solveQp1(def.hand, com, dZ, contact);
  const Qp2Result q2 = solveQp2McCormick(def.hand, com, dZ, box, contact, w.qp2);
  const HandForce qe = solveQp2Exact(def.hand, com, dZ, box, contact, w.qp2_exact);
  const bool ok1 = q1.status == HandStatus::Optimal;
  const bool ok2 = q2.force.status == HandStatus::Optimal;
  const bool oke = qe.status == HandStatus::Optimal;
  if (q1.status == HandStatus::SolverFailure || q2.force.status == HandStatus::SolverFailure ||
      qe.status == HandStatus::SolverFailure || q1.status == HandStatus::InvalidInput ||
      q2.force.status == HandStatus::InvalidInput || qe.status == HandStatus::InvalidInput) {
    ++acc.failures;
  }
  if (ok1) countForce(acc, 0, q1);
  if (ok2) {
    countForce(acc, 1, q2.force);
    acc.gap_sum += q2.check.line_gap;
    acc.gap_max = std::max(acc.gap_max, q2.check.line_gap);
    acc.pyramid_max = std::max(acc.pyramid_max, q2.check.pyramid_violation);
    acc.zmp_max = std::max(acc.zmp_max, q2.check.zmp_error);
    acc.slack_box_max = std::max(acc.slack_box_max, q2.check.slack_box_violation);
    if (q2.check.line_gap > 1e-3) ++acc.gap_cases;
  }
  if (oke) {
    countForce(acc, 2, qe);
    const Eigen::Vector2d shift = zmpShift(def.hand, com, contact.p_WC, qe.f_W);
    acc.exact_zmp_max = std::max(acc.exact_zmp_max, (shift - (dZ + qe.S_z)).cwiseAbs().maxCoeff());
  }
  // containments; McCormick also pays slack_weight |S|^2, at most 2 slack_max^2 of it
  const double slack_allowance = 2.0 * def.hand.slack_weight * def.slack_max * def.slack_max;
  const auto above = [](double a, double b) { return a > b + 1e-6 * (1.0 + std::abs(b)); };
  if ((ok1 && !oke) || (oke && !ok2)) ++acc.ordering;
  if (ok1 && oke && above(qe.cost, q1.cost)) ++acc.ordering;
  if (oke && ok2 && above(q2.force.cost, qe.cost + slack_allowance)) ++acc.ordering;
}

void requireField(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("HandBenchmarkDef.") + field + " " + what);
}

}  // namespace

HandBenchmarkDef defaultHandBenchmarkDef() { return HandBenchmarkDef{}; }

void validateHandBenchmarkDef(const HandBenchmarkDef& def) {
  requireField(def.cases >= 1, "cases", "must be >= 1, got " + std::to_string(def.cases));
  requireField(def.pool_size >= 1, "pool_size",
               "must be >= 1, got " + std::to_string(def.pool_size));
  requireField(std::isfinite(def.mu_min) && def.mu_min > 0.0, "mu_min", "must be > 0");
  requireField(std::isfinite(def.mu_max) && def.mu_max >= def.mu_min, "mu_max",
               "must be >= mu_min");
  requireField(def.dz_max.allFinite() && (def.dz_max.array() >= 0.0).all(), "dz_max",
               "must be finite and >= 0 [m]");
  requireField(std::isfinite(def.slack_max) && def.slack_max >= 0.0, "slack_max",
               "must be >= 0 [m]");
  requireField(std::isfinite(def.acc_max) && def.acc_max >= 0.0, "acc_max",
               "must be >= 0 [m/s^2]");
  requireField(std::isfinite(def.normal_max_tilt) && def.normal_max_tilt >= 0.0 &&
                   def.normal_max_tilt <= 3.141592653589793,
               "normal_max_tilt", "must be in [0, pi] [rad]");
  requireField(def.nominal_normal.allFinite() && def.nominal_normal.norm() > 1e-9,
               "nominal_normal", "must be a finite non-zero vector");
  requireField(def.p_WCom.allFinite() && def.p_WCom.z() > 0.0, "p_WCom",
               "must be finite with z > 0 [m]");
  requireField(def.p_WC.allFinite() && def.p_WC.z() > 0.0, "p_WC",
               "must be finite with z > 0 [m]");
  requireField(std::isfinite(def.fn_max) && def.fn_max > 0.0, "fn_max", "must be > 0 [N]");
  validateHandDef(def.hand);
}

HandBenchmarkResult runHandBenchmark(const HandBenchmarkDef& def, int n_threads) {
  validateHandBenchmarkDef(def);
  std::vector<PoolEntry> pool(static_cast<std::size_t>(def.pool_size));
  for (int j = 0; j < def.pool_size; ++j) pool[static_cast<std::size_t>(j)] = drawPoolEntry(def, j);

  const std::int64_t n_blocks = (def.cases + kBlock - 1) / kBlock;
  std::vector<Accum> blocks(static_cast<std::size_t>(n_blocks));
  std::atomic<std::int64_t> next{0};
  const auto work = [&]() {
    Worker w;
    for (;;) {
      const std::int64_t b = next.fetch_add(1);
      if (b >= n_blocks) return;
      Accum acc;
      const std::int64_t end = std::min(def.cases, (b + 1) * kBlock);
      for (std::int64_t i = b * kBlock; i < end; ++i) runCase(def, pool, i, w, acc);
      blocks[static_cast<std::size_t>(b)] = acc;
    }
  };
  int threads = n_threads > 0 ? n_threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min<int>(threads, static_cast<int>(n_blocks)));
  std::vector<std::thread> pool_threads;
  for (int t = 1; t < threads; ++t) pool_threads.emplace_back(work);
  work();
  for (std::thread& t : pool_threads) t.join();

  // reduce in block order: independent of which thread ran which block
  Accum total;
  for (const Accum& a : blocks) total.add(a);
  HandBenchmarkResult r;
  r.cases = def.cases;
  ForceStats* stats[3] = {&r.qp1, &r.qp2, &r.qp2_exact};
  for (int q = 0; q < 3; ++q) {
    stats[q]->successes = total.ok[q];
    stats[q]->success_rate = static_cast<double>(total.ok[q]) / static_cast<double>(def.cases);
    stats[q]->mean_force =
        total.ok[q] > 0 ? total.force_sum[q] / static_cast<double>(total.ok[q]) : 0.0;
    stats[q]->max_force = total.force_max[q];
  }
  r.qp2_max_line_gap = total.gap_max;
  r.qp2_mean_line_gap = total.ok[1] > 0 ? total.gap_sum / static_cast<double>(total.ok[1]) : 0.0;
  r.qp2_max_pyramid_violation = total.pyramid_max;
  r.qp2_max_zmp_error = total.zmp_max;
  r.qp2_gap_cases = total.gap_cases;
  r.qp2_exact_max_zmp_error = total.exact_zmp_max;
  r.qp2_max_consistent_slack_violation = total.slack_box_max;
  r.solver_failures = total.failures;
  r.ordering_violations = total.ordering;
  return r;
}

}  // namespace pushsim::control
