#include "control/walking/footstep_replan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/walking/footstep_checks.hpp"

namespace pushsim::control {
namespace {

// when step k's single support begins (k = n: the final double support) [s, plan clock]
double liftoffTime(const FootstepPlan& plan, int k) {
  double t = plan.t_start + plan.initial_double_support;
  for (int i = 0; i < k; ++i) {
    const Footstep& s = plan.steps[static_cast<std::size_t>(i)];
    t += s.single_support + s.double_support;
  }
  return t;
}

// the steps started plus those lifting off before t_now + horizon
int committedSteps(const FootstepPlan& old, int k, double t_now, double horizon) {
  const int n = static_cast<int>(old.steps.size());
  while (k < n && liftoffTime(old, k) < t_now + horizon) ++k;
  return k;
}

void checkArguments(const FootstepPlan& old, int k, double t_now, double horizon) {
  if (!(std::isfinite(horizon) && horizon >= 0.0)) {
    throw std::invalid_argument("replanning: the commit horizon must be finite and >= 0 s, got " +
                                formatNumber(horizon));
  }
  const int n = static_cast<int>(old.steps.size());
  if (k < 0 || k > n) {
    throw std::invalid_argument("replanning: " + std::to_string(k) + " steps started of a plan of " +
                                std::to_string(n));
  }
  if (!std::isfinite(t_now)) throw std::invalid_argument("replanning: the time is not finite");
  if (k < n && t_now >= liftoffTime(old, k)) {
    const Footstep& s = old.steps[static_cast<std::size_t>(k)];
    throw std::invalid_argument("replanning: step " + std::to_string(k) + " (" + toString(s.side) +
                                ") should have lifted off at " + formatNumber(liftoffTime(old, k)) +
                                " s, before " + formatNumber(t_now) + " s: the count of started steps (" +
                                std::to_string(k) + ") is stale");
  }
}

// the soles once the first k steps have landed
void solesAfter(const FootstepPlan& plan, int k, SolePose2 out[2]) {
  out[0] = plan.start[0];
  out[1] = plan.start[1];
  for (int i = 0; i < k; ++i) {
    const Footstep& s = plan.steps[static_cast<std::size_t>(i)];
    out[index(s.side)] = s.target;
  }
}

FootstepPlan freshWalk(const GaitDef& def, const SolePose2 soles[2], double t_now) {
  GaitDef d = def;
  d.start = std::max(0.0, t_now + kReplanLead);
  return makeFootstepPlan(d, soles);
}

// walks whose feet alternate by nature; sideways and turning lead with their own foot
bool alternates(GaitPattern p) {
  return p == GaitPattern::InPlace || p == GaitPattern::Forward || p == GaitPattern::Backward;
}

FirstFoot firstFootOf(Side side) { return side == Side::Left ? FirstFoot::Left : FirstFoot::Right; }

}  // namespace

bool walkingAt(const FootstepPlan& plan, int steps_started, double t_now) {
  const int n = static_cast<int>(plan.steps.size());
  if (n == 0) return false;
  if (steps_started == 0 && t_now < plan.t_start) return false;
  if (steps_started >= n && t_now >= liftoffTime(plan, n)) return false;
  return true;
}

FootstepPlan replanFootsteps(const FootstepPlan& old, int steps_started, const GaitDef& def,
                             double t_now, double commit_horizon) {
  checkArguments(old, steps_started, t_now, commit_horizon);
  validateGaitDef(def);
  SolePose2 soles[2];
  // standing before or after the walk: a fresh one
  if (!walkingAt(old, steps_started, t_now)) {
    solesAfter(old, steps_started, soles);
    return freshWalk(def, soles, t_now);
  }
  const int k = committedSteps(old, steps_started, t_now, commit_horizon);
  solesAfter(old, k, soles);
  // the first shift under way towards the other foot's stance, nothing committed: start over
  if (k == 0 && firstFoot(def) != old.steps.front().side) return freshWalk(def, soles, t_now);

  // a plan either steps or only shifts the weight (FootstepPlan::lift_feet), throughout
  if (def.lift != old.lift_feet) {
    throw std::invalid_argument(std::string("lift: the walk in progress ") +
                                (old.lift_feet ? "steps" : "only shifts its weight") +
                                "; a gait with lift " + (def.lift ? "true" : "false") +
                                " can follow it once it stands");
  }
  GaitDef d = def;
  if (k > 0 && def.first_foot == FirstFoot::Auto && alternates(def.pattern)) {
    d.first_foot = firstFootOf(otherSide(old.steps[static_cast<std::size_t>(k - 1)].side));
  }
  const FootstepPlan added = makeFootstepPlan(d, soles);
  FootstepPlan out = old;
  out.steps.resize(static_cast<std::size_t>(k));
  out.steps.insert(out.steps.end(), added.steps.begin(), added.steps.end());
  out.final_double_support = def.final_double_support;
  return out;
}

FootstepPlan stopFootsteps(const FootstepPlan& old, int steps_started, const GaitDef& def, double t_now,
                           double commit_horizon) {
  checkArguments(old, steps_started, t_now, commit_horizon);
  validateGaitDef(def);
  const int n = static_cast<int>(old.steps.size());
  if (!walkingAt(old, steps_started, t_now)) {
    if (n == 0) throw std::invalid_argument("not walking: the plan has no steps");
    if (steps_started == 0) {
      throw std::invalid_argument("not walking yet: the walk begins at " + formatNumber(old.t_start) + " s");
    }
    throw std::invalid_argument("not walking: the last step has landed (the walk ends at " +
                                formatNumber(planEndTime(old)) + " s)");
  }
  const int k = committedSteps(old, steps_started, t_now, commit_horizon);
  FootstepPlan out = old;
  out.steps.resize(static_cast<std::size_t>(k));
  SolePose2 soles[2];
  solesAfter(old, k, soles);
  // the foot after the last kept step comes beside it; before any step, the first foot
  // steps where it stands (beside the other)
  const Side last_side = k > 0 ? out.steps.back().side : otherSide(old.steps.front().side);
  const SolePose2& last = soles[index(last_side)];
  const Side other = otherSide(last_side);
  const double width = def.step_width ? *def.step_width : stanceWidth(old.start);
  // squared up beside the last footprint: its heading, `width` to the other side
  const SolePose2 target{last.toWorld(Eigen::Vector2d(0.0, last_side == Side::Left ? -width : width)), last.yaw};
  const SolePose2& now = soles[index(other)];
  const bool squared = (now.p_W - target.p_W).norm() <= 1e-9 && std::abs(wrapAngle(now.yaw - target.yaw)) <= 1e-9;
  // the walk ends as planned within the horizon anyway
  if (k == n && squared) return old;
  out.final_double_support = def.final_double_support;
  out.steps.push_back({other, target, def.single_support, def.double_support});
  return out;
}

}  // namespace pushsim::control
