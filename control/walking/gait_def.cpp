#include "control/walking/gait_def.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushsim::control {
namespace {

// a generous bound against typos such as "steps: 40000"
constexpr int kMaxSteps = 1000;

struct PatternName {
  GaitPattern pattern;
  const char* name;
};
constexpr PatternName kPatterns[] = {
    {GaitPattern::InPlace, "in_place"},           {GaitPattern::Forward, "forward"},
    {GaitPattern::Backward, "backward"},          {GaitPattern::SidewaysLeft, "sideways_left"},
    {GaitPattern::SidewaysRight, "sideways_right"}, {GaitPattern::TurnLeft, "turn_left"},
    {GaitPattern::TurnRight, "turn_right"},       {GaitPattern::List, "list"},
};

bool isStraight(GaitPattern p) { return p == GaitPattern::Forward || p == GaitPattern::Backward; }
bool isSideways(GaitPattern p) {
  return p == GaitPattern::SidewaysLeft || p == GaitPattern::SidewaysRight;
}
bool isTurning(GaitPattern p) { return p == GaitPattern::TurnLeft || p == GaitPattern::TurnRight; }
bool takesDistance(GaitPattern p) { return isStraight(p) || isSideways(p); }

void requirePositive(std::vector<DefProblem>& out, const std::string& field, double value,
                     const char* unit) {
  if (!(std::isfinite(value) && value > 0.0)) {
    out.push_back({field, std::string("must be finite and > 0 ") + unit + ", got " +
                              formatNumber(value)});
  }
}

void requireNonNegative(std::vector<DefProblem>& out, const std::string& field, double value,
                        const char* unit) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    out.push_back({field, std::string("must be finite and >= 0 ") + unit + ", got " +
                              formatNumber(value)});
  }
}

// advancing steps (straight) or pairs (sideways) that cover the distance with steps no
// longer than step_length; the tolerance keeps 1.0 / 0.25 at 4, not 5
// (capped past kMaxSteps, so that the cast stays defined)
int distanceSegments(double distance, double step_length) {
  const double n = std::ceil(distance / step_length - 1e-9);
  return n > kMaxSteps ? kMaxSteps + 1 : std::max(1, static_cast<int>(n));
}

GaitTiming timingOf(const GaitDef& def) {
  return {def.single_support, def.double_support, def.start, def.initial_double_support,
          def.final_double_support};
}

}  // namespace

const char* toString(GaitPattern p) {
  for (const PatternName& n : kPatterns) {
    if (n.pattern == p) return n.name;
  }
  return "unknown";
}

std::optional<GaitPattern> parseGaitPattern(std::string_view name) {
  for (const PatternName& n : kPatterns) {
    if (name == n.name) return n.pattern;
  }
  return std::nullopt;
}

const char* toString(FirstFoot f) {
  switch (f) {
    case FirstFoot::Auto: return "auto";
    case FirstFoot::Left: return "left";
    case FirstFoot::Right: return "right";
  }
  return "unknown";
}

std::optional<FirstFoot> parseFirstFoot(std::string_view name) {
  for (FirstFoot f : {FirstFoot::Auto, FirstFoot::Left, FirstFoot::Right}) {
    if (name == toString(f)) return f;
  }
  return std::nullopt;
}

std::vector<DefProblem> gaitDefProblems(const GaitDef& def) {
  std::vector<DefProblem> out;
  const GaitPattern p = def.pattern;
  if (!def.lift && p != GaitPattern::InPlace) {
    out.push_back({"lift", std::string("false applies to pattern in_place only, got ") + toString(p)});
  }
  if (p != GaitPattern::List) {
    if (def.distance && !takesDistance(p)) {
      out.push_back({"distance", std::string("does not apply to pattern ") + toString(p) +
                                     " (forward, backward and sideways only)"});
    }
    if (!def.distance || !takesDistance(p)) {
      if (def.steps < 1 || def.steps > kMaxSteps) {
        out.push_back({"steps", "must be in 1.." + std::to_string(kMaxSteps) + ", got " +
                                    std::to_string(def.steps)});
      } else if ((isSideways(p) || isTurning(p)) && def.steps % 2 != 0) {
        out.push_back({"steps", std::string(toString(p)) +
                                    " goes in pairs (a step out, the other foot follows): must "
                                    "be even, got " + std::to_string(def.steps)});
      }
    }
    if (takesDistance(p)) {
      requirePositive(out, "step_length", def.step_length, "[m]");
      if (def.distance) {
        requirePositive(out, "distance", *def.distance, "[m]");
        if (std::isfinite(*def.distance) && *def.distance > 0.0 && def.step_length > 0.0 &&
            gaitStepCount(def) > kMaxSteps) {
          out.push_back({"distance", "needs more than " + std::to_string(kMaxSteps) +
                                         " steps of step_length " + formatNumber(def.step_length) +
                                         " m"});
        }
      }
    }
    if (def.step_width) {
      if (p == GaitPattern::InPlace) {
        out.push_back({"step_width", "does not apply to pattern in_place (the feet land where "
                                     "they are)"});
      } else {
        requirePositive(out, "step_width", *def.step_width, "[m]");
      }
    }
    if (isTurning(p)) {
      requirePositive(out, "turn", def.turn, "[rad]");
      if (def.turn >= M_PI) out.push_back({"turn", "must be < pi rad, got " + formatNumber(def.turn)});
      requireNonNegative(out, "turn_radius", def.turn_radius, "[m]");
    }
  } else {
    if (def.list.empty()) out.push_back({"steps", "the list has no steps"});
    if (def.list.size() > static_cast<std::size_t>(kMaxSteps)) {
      out.push_back({"steps", "the list has more than " + std::to_string(kMaxSteps) + " steps"});
    }
    if (def.first_foot != FirstFoot::Auto) {
      out.push_back({"first_foot", "does not apply to pattern list (each step names its side)"});
    }
    if (def.distance) out.push_back({"distance", "does not apply to pattern list"});
    if (def.step_width) out.push_back({"step_width", "does not apply to pattern list"});
    for (std::size_t i = 0; i < def.list.size(); ++i) {
      const GaitListStep& s = def.list[i];
      const std::string item = "steps[" + std::to_string(i) + "]";
      if (!s.target_Start.p_W.allFinite() || !std::isfinite(s.target_Start.yaw)) {
        out.push_back({item, "the target pose must be finite"});
      }
      if (s.single_support) requirePositive(out, item + ".single_support", *s.single_support, "[s]");
      if (s.double_support) {
        requireNonNegative(out, item + ".double_support", *s.double_support, "[s]");
      }
    }
  }
  requirePositive(out, "single_support", def.single_support, "[s]");
  requireNonNegative(out, "double_support", def.double_support, "[s]");
  requireNonNegative(out, "start", def.start, "[s]");
  requirePositive(out, "initial_double_support", def.initial_double_support, "[s]");
  requirePositive(out, "final_double_support", def.final_double_support, "[s]");
  requireNonNegative(out, "wall_clearance", def.wall_clearance, "[m]");
  for (DefProblem& problem : stepReachDefProblems(def.reach)) out.push_back(std::move(problem));
  return out;
}

void validateGaitDef(const GaitDef& def) {
  const std::vector<DefProblem> problems = gaitDefProblems(def);
  if (!problems.empty()) {
    throw std::invalid_argument(problems.front().field + ": " + problems.front().message);
  }
}

Side firstFoot(const GaitDef& def) {
  switch (def.first_foot) {
    case FirstFoot::Left: return Side::Left;
    case FirstFoot::Right: return Side::Right;
    case FirstFoot::Auto: break;
  }
  switch (def.pattern) {
    case GaitPattern::SidewaysRight:
    case GaitPattern::TurnRight: return Side::Right;
    case GaitPattern::List: return def.list.empty() ? Side::Left : def.list.front().side;
    default: return Side::Left;
  }
}

int gaitStepCount(const GaitDef& def) {
  if (def.pattern == GaitPattern::List) return static_cast<int>(def.list.size());
  if (!def.distance || !takesDistance(def.pattern)) return def.steps;
  const int segments = distanceSegments(*def.distance, def.step_length);
  return isStraight(def.pattern) ? segments + 1 : 2 * segments;
}

FootstepPlan makeFootstepPlan(const GaitDef& def, const SolePose2 start[2]) {
  validateGaitDef(def);
  const GaitTiming timing = timingOf(def);
  const Side first = firstFoot(def);
  const double width = def.step_width ? *def.step_width : stanceWidth(start);
  const int steps = gaitStepCount(def);
  // with a distance, the steps are shortened to cover it exactly
  double length = def.step_length;
  if (def.distance && takesDistance(def.pattern)) {
    length = *def.distance / distanceSegments(*def.distance, def.step_length);
  }
  switch (def.pattern) {
    case GaitPattern::InPlace: {
      FootstepPlan plan = walkInPlace(start, steps, first, timing);
      plan.lift_feet = def.lift;
      return plan;
    }
    case GaitPattern::Forward: return walkStraight(start, steps, length, width, first, timing);
    case GaitPattern::Backward: return walkStraight(start, steps, -length, width, first, timing);
    case GaitPattern::SidewaysLeft:
      return walkSideways(start, steps, length, width, Side::Left, first, timing);
    case GaitPattern::SidewaysRight:
      return walkSideways(start, steps, length, width, Side::Right, first, timing);
    case GaitPattern::TurnLeft:
      return walkTurning(start, steps, def.turn, def.turn_radius, width, first, timing);
    case GaitPattern::TurnRight:
      return walkTurning(start, steps, -def.turn, def.turn_radius, width, first, timing);
    case GaitPattern::List: break;
  }
  const SolePose2 M0 = startFrame(start);
  std::vector<Footstep> steps_W;
  steps_W.reserve(def.list.size());
  for (const GaitListStep& s : def.list) {
    const SolePose2 target{M0.toWorld(s.target_Start.p_W), wrapAngle(M0.yaw + s.target_Start.yaw)};
    steps_W.push_back({s.side, target, s.single_support.value_or(def.single_support),
                       s.double_support.value_or(def.double_support)});
  }
  return explicitFootstepPlan(start, std::move(steps_W), timing);
}

FootstepCheckDef footstepCheckDef(const GaitDef& def) { return {def.wall_clearance, def.reach}; }

}  // namespace pushsim::control
