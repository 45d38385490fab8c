#include "control/walking/gait_timeline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "control/walking/footstep_checks.hpp"

namespace pushsim::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

WeightBearing onFoot(Side side) { return side == Side::Left ? WeightBearing::Left : WeightBearing::Right; }

GaitPhaseType singleSupportOn(Side stance) {
  return stance == Side::Left ? GaitPhaseType::LeftSingleSupport : GaitPhaseType::RightSingleSupport;
}

// appends phases with the soles at their start and the end state given; counts occurrences
class PhaseBuilder {
 public:
  explicit PhaseBuilder(const SolePose2 start[2]) {
    sole_[0] = start[0];
    sole_[1] = start[1];
  }

  void add(GaitPhaseType type, double t_begin, double t_end, int step, WeightBearing from,
           WeightBearing to, bool standing, const Footstep* swing = nullptr) {
    GaitPhase p;
    p.type = type;
    p.t_begin = t_begin;
    p.t_end = t_end;
    p.step = step;
    p.occurrence = standing ? 0 : ++count_[static_cast<int>(type)];
    p.weight_from = from;
    p.weight_to = to;
    p.standing = standing;
    for (int i = 0; i < 2; ++i) p.sole[i] = sole_[i];
    if (swing != nullptr) sole_[index(swing->side)] = swing->target;
    for (int i = 0; i < 2; ++i) p.sole_end[i] = sole_[i];
    phases.push_back(p);
  }

  std::vector<GaitPhase> phases;

 private:
  SolePose2 sole_[2];
  int count_[3] = {0, 0, 0};
};

}  // namespace

const char* toString(GaitPhaseType type) {
  switch (type) {
    case GaitPhaseType::DoubleSupport: return "double_support";
    case GaitPhaseType::LeftSingleSupport: return "left_single_support";
    case GaitPhaseType::RightSingleSupport: return "right_single_support";
  }
  return "unknown";
}

std::optional<GaitPhaseType> parseGaitPhaseType(std::string_view name) {
  for (GaitPhaseType t : {GaitPhaseType::DoubleSupport, GaitPhaseType::LeftSingleSupport,
                          GaitPhaseType::RightSingleSupport}) {
    if (name == toString(t)) return t;
  }
  return std::nullopt;
}

bool isStance(GaitPhaseType type, Side side) {
  switch (type) {
    case GaitPhaseType::DoubleSupport: return true;
    case GaitPhaseType::LeftSingleSupport: return side == Side::Left;
    case GaitPhaseType::RightSingleSupport: return side == Side::Right;
  }
  return true;
}

std::optional<Side> swingSide(GaitPhaseType type) {
  switch (type) {
    case GaitPhaseType::LeftSingleSupport: return Side::Right;
    case GaitPhaseType::RightSingleSupport: return Side::Left;
    case GaitPhaseType::DoubleSupport: break;
  }
  return std::nullopt;
}

GaitTimeline makeGaitTimeline(const FootstepPlan& plan) {
  // a plan without steps is a robot that stands (a walking controller before its first walk,
  // or a walk stopped before its first lift-off); every other timing finding is an error
  for (const FootstepViolation& v : checkFootstepTimings(plan)) {
    if (v.kind != FootstepViolationKind::NoSteps) throw std::invalid_argument(v.message);
  }
  const std::vector<Footstep>& steps = plan.steps;
  const int n = static_cast<int>(steps.size());
  PhaseBuilder b(plan.start);
  if (n == 0) {
    b.add(GaitPhaseType::DoubleSupport, -kInf, kInf, -1, WeightBearing::Both, WeightBearing::Both, true);
    GaitTimeline standing;
    standing.phases = std::move(b.phases);
    standing.t_start = plan.t_start;
    standing.t_end = plan.t_start;
    return standing;
  }
  b.phases.reserve(2 * steps.size() + 4);
  double t = plan.t_start;
  using WB = WeightBearing;
  const GaitPhaseType DS = GaitPhaseType::DoubleSupport;
  b.add(DS, -kInf, t, -1, WB::Both, WB::Both, true);
  const WB first_stance = onFoot(otherSide(steps.front().side));
  b.add(DS, t, t + plan.initial_double_support, -1, WB::Both, first_stance, false);
  t += plan.initial_double_support;
  for (int k = 0; k < n; ++k) {
    const Footstep& s = steps[k];
    const Side stance = otherSide(s.side);
    b.add(singleSupportOn(stance), t, t + s.single_support, k, onFoot(stance), onFoot(stance),
          false, &s);
    t += s.single_support;
    if (s.double_support > 0.0) {
      // the weight moves to the next stance foot; after the last step it stays until the
      // final double support recentres it
      const WB next = k + 1 < n ? onFoot(otherSide(steps[k + 1].side)) : onFoot(stance);
      b.add(DS, t, t + s.double_support, k, onFoot(stance), next, false);
      t += s.double_support;
    }
  }
  const WB last_stance = onFoot(otherSide(steps.back().side));
  b.add(DS, t, t + plan.final_double_support, n, last_stance, WB::Both, false);
  t += plan.final_double_support;
  b.add(DS, t, kInf, n, WB::Both, WB::Both, true);
  GaitTimeline timeline;
  timeline.phases = std::move(b.phases);
  timeline.t_start = plan.t_start;
  timeline.t_end = t;
  return timeline;
}

void retimeGaitTimeline(const FootstepPlan& plan, GaitTimeline& timeline) {
  const std::vector<Footstep>& steps = plan.steps;
  std::size_t count = steps.empty() ? 1 : 4;
  for (const Footstep& s : steps) count += s.double_support > 0.0 ? 2 : 1;
  if (count != timeline.phases.size()) {
    throw std::invalid_argument("retimeGaitTimeline: the plan has " + std::to_string(count) +
                                " phases, the timeline " + std::to_string(timeline.phases.size()));
  }
  const auto positive = [](double d) { return std::isfinite(d) && d > 0.0; };
  if (!steps.empty() && !(positive(plan.initial_double_support) && positive(plan.final_double_support))) {
    throw std::invalid_argument("retimeGaitTimeline: the initial and final double supports must be > 0 s");
  }
  for (const Footstep& s : steps) {
    if (!positive(s.single_support) || !(std::isfinite(s.double_support) && s.double_support >= 0.0)) {
      throw std::invalid_argument("retimeGaitTimeline: a step's single support must be > 0 s and its double "
                                  "support >= 0 s");
    }
  }
  timeline.t_start = plan.t_start;
  if (steps.empty()) {
    timeline.t_end = plan.t_start;
    return;
  }
  // the accumulation of makeGaitTimeline, so that the times are its own to the bit; each
  // phase must be the one the plan makes there (the same step, single or double)
  const int n = static_cast<int>(steps.size());
  std::size_t i = 0;
  const auto set = [&](double t_begin, double t_end, int step, bool single) {
    GaitPhase& p = timeline.phases[i++];
    if (p.step != step || (p.type != GaitPhaseType::DoubleSupport) != single) {
      throw std::invalid_argument("retimeGaitTimeline: phase " + std::to_string(i - 1) +
                                  " of the timeline is not the plan's (another double support)");
    }
    p.t_begin = t_begin;
    p.t_end = t_end;
  };
  double t = plan.t_start;
  set(-kInf, t, -1, false);
  set(t, t + plan.initial_double_support, -1, false);
  t += plan.initial_double_support;
  for (int k = 0; k < n; ++k) {
    const Footstep& s = steps[static_cast<std::size_t>(k)];
    set(t, t + s.single_support, k, true);
    t += s.single_support;
    if (s.double_support > 0.0) {
      set(t, t + s.double_support, k, false);
      t += s.double_support;
    }
  }
  set(t, t + plan.final_double_support, n, false);
  t += plan.final_double_support;
  set(t, kInf, n, false);
  timeline.t_end = t;
}

int phaseIndexAt(const GaitTimeline& timeline, double t) {
  assert(!std::isnan(t));
  const std::vector<GaitPhase>& ph = timeline.phases;
  // the last phase whose t_begin <= t: the first one begins at -inf, so there is one
  const auto it = std::upper_bound(ph.begin() + 1, ph.end(), t,
                                   [](double time, const GaitPhase& p) { return time < p.t_begin; });
  return static_cast<int>(it - ph.begin()) - 1;
}

int phaseIndexFrom(const GaitTimeline& timeline, int hint, double t) {
  assert(!std::isnan(t));
  const std::vector<GaitPhase>& ph = timeline.phases;
  const int last = static_cast<int>(ph.size()) - 1;
  int i = std::clamp(hint, 0, last);
  while (i > 0 && t < ph[i].t_begin) --i;
  while (i < last && t >= ph[i + 1].t_begin) ++i;
  return i;
}

double phaseFraction(const GaitPhase& phase, double t) {
  if (phase.standing) return 0.0;
  return std::clamp((t - phase.t_begin) / phase.duration(), 0.0, 1.0);
}

double resolvePhaseTrigger(const GaitTimeline& timeline, const PhaseTrigger& trigger) {
  if (!(trigger.fraction >= 0.0 && trigger.fraction <= 1.0)) {
    throw std::invalid_argument("phase trigger: fraction " + formatNumber(trigger.fraction) +
                                " is outside [0, 1]");
  }
  if (trigger.occurrence < 1) {
    throw std::invalid_argument("phase trigger: occurrence must be >= 1, got " +
                                std::to_string(trigger.occurrence));
  }
  int count = 0;
  for (const GaitPhase& p : timeline.phases) {
    if (p.standing || p.type != trigger.type) continue;
    ++count;
    if (p.occurrence == trigger.occurrence) return p.t_begin + trigger.fraction * p.duration();
  }
  throw std::invalid_argument("phase trigger: there is no " + std::string(toString(trigger.type)) +
                              " " + std::to_string(trigger.occurrence) + ": the gait has " +
                              std::to_string(count));
}

bool inStanceAt(const GaitTimeline& timeline, double t, Side side) {
  return isStance(timeline.phases[phaseIndexAt(timeline, t)].type, side);
}

std::optional<Side> swingSideAt(const GaitTimeline& timeline, double t) {
  return swingSide(timeline.phases[phaseIndexAt(timeline, t)].type);
}

double swingProgressAt(const GaitTimeline& timeline, double t) {
  const GaitPhase& p = timeline.phases[phaseIndexAt(timeline, t)];
  return p.type == GaitPhaseType::DoubleSupport ? 0.0 : phaseFraction(p, t);
}

double nextTouchdownAt(const GaitTimeline& timeline, double t) {
  const std::vector<GaitPhase>& ph = timeline.phases;
  for (std::size_t i = static_cast<std::size_t>(phaseIndexAt(timeline, t)); i < ph.size(); ++i) {
    if (ph[i].type != GaitPhaseType::DoubleSupport) return ph[i].t_end;
  }
  return kInf;
}

}  // namespace pushsim::control
