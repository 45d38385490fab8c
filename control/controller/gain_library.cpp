#include "control/controller/gain_library.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <stdexcept>
#include <thread>

#include "control/controller/lqr_params.hpp"

namespace pushsim::control {

GainSet designGainSet(const ControllerContext& base, LqrCost cost, const ParamValues& params,
                      const GainPoseDef& pose) {
  const Model& model = *base.model;
  GainSet set;
  set.support = pose.support;
  set.label = pose.label;
  set.ctx = base;
  set.ctx.left_support = supports(pose.support, Side::Left);
  set.ctx.right_support = supports(pose.support, Side::Right);
  set.ctx.q_ref = pose.q;
  set.ctx.motions.clear();

  ParamValues p = params;
  p.at("left_load_share")[0] = pose.left_share;
  const bool one_foot = pose.support != SupportState::Double;
  const std::string& swing_sole = pose.support == SupportState::Left ? base.right_sole_frame : base.left_sole_frame;
  if (one_foot) {
    const double factor = params.at("swing_leg_R")[0];
    for (const int j : model.chainJoints(model.frameIndex(swing_sole))) p.at("R")[j] *= factor;
  }
  LqrProblem problem = lqrProblemFromParams(set.ctx, cost, p);
  if (one_foot) {
    FrameLqrWeights sole;
    sole.frame = swing_sole;
    sole.pose.setConstant(params.at("swing_sole_weight")[0]);
    sole.rate.setConstant(params.at("swing_sole_rate_weight")[0]);
    problem.frame_costs.push_back(sole);
  }
  set.gains = std::make_shared<const LqrGains>(designLqr(model, problem));
  if (set.gains->status != LqrStatus::Ok) {
    throw std::invalid_argument("gain library: the design '" + pose.label + "' failed (" +
                                toString(set.gains->status) + "): " + set.gains->message);
  }
  ParamValues guard_params = params;
  if (one_foot) guard_params.at("cop_margin")[0] = params.at("one_foot_cop_margin")[0];
  set.cop_guard = copGuardFromParams(set.ctx, guard_params);
  set.wrench_guard = wrenchGuardFromParams(set.ctx, params);
  return set;
}

std::shared_ptr<const GainLibrary> designGainLibrary(const ControllerContext& ctx, LqrCost cost,
                                                     const ParamValues& params,
                                                     const std::vector<GainPoseDef>& poses,
                                                     int threads) {
  const int n = static_cast<int>(poses.size());
  auto library = std::make_shared<GainLibrary>();
  library->sets.resize(static_cast<size_t>(n));
  std::vector<std::exception_ptr> errors(static_cast<size_t>(n));
  std::atomic<int> next{0};
  auto work = [&]() {
    for (int i = next++; i < n; i = next++) {
      try {
        library->sets[static_cast<size_t>(i)] = designGainSet(ctx, cost, params, poses[static_cast<size_t>(i)]);
      } catch (...) {
        errors[static_cast<size_t>(i)] = std::current_exception();
      }
    }
  };
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, n);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return library;
}

int nearestGainSet(const GainLibrary& library, SupportState support, const Eigen::VectorXd& q) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(library.sets.size()); ++i) {
    const GainSet& s = library.sets[static_cast<size_t>(i)];
    if (s.support != support) continue;
    const Eigen::Index nj = q.size() - 7;
    const double d = (q.tail(nj) - s.ctx.q_ref.tail(nj)).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

double gainDistance(const GainSet& a, const GainSet& b) { return (a.gains->K - b.gains->K).norm(); }

}  // namespace pushsim::control
