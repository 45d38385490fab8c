#include "control/walking/footstep_checks.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace pushsim::control {
namespace {

using Kind = FootstepViolationKind;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "step 3 (left)", "start (right)" or "plan"
std::string subject(int step, std::optional<Side> side) {
  std::string s = step == kPlanStart ? (side ? "start" : "plan") : "step " + std::to_string(step);
  if (side) s += std::string(" (") + toString(*side) + ")";
  return s;
}

void add(std::vector<FootstepViolation>& out, Kind kind, int step, std::optional<Side> side,
         double value, double limit, const std::string& what) {
  out.push_back({kind, step, side, value, limit, subject(step, side) + ": " + what});
}

bool finitePose(const SolePose2& X) { return X.p_W.allFinite() && std::isfinite(X.yaw); }

void checkWall(std::vector<FootstepViolation>& out, const WallLine& wall, double clearance,
               int step, Side side, const SolePose2& X) {
  const double d = wallDistance(wall, X.p_W);
  if (d >= clearance) return;
  const char* verb = step == kPlanStart ? "stands " : "lands ";
  std::string what = verb + formatNumber(d) + " m from the wall's face";
  if (d < 0.0) what += " (behind it)";
  add(out, Kind::WallClearance, step, side, d, clearance,
      what + ", less than wall_clearance " + formatNumber(clearance) + " m");
}

// the target of step k seen from the stance sole S (the other foot)
void checkReach(std::vector<FootstepViolation>& out, const StepReachDef& reach, int k,
                const Footstep& step, const SolePose2& X_WS) {
  const Eigen::Vector2d p_S = X_WS.toSole(step.target.p_W);
  const double s = step.side == Side::Left ? 1.0 : -1.0;
  const double width = s * p_S.y();  // to the swing foot's own side
  const double yaw = wrapAngle(step.target.yaw - X_WS.yaw);
  const std::string stance = std::string(toString(otherSide(step.side))) + " stance sole";
  const std::string outward = step.side == Side::Left ? "to the left of the " : "to the right of the ";
  if (p_S.x() > reach.forward) {
    add(out, Kind::TooFarForward, k, step.side, p_S.x(), reach.forward,
        "lands " + formatNumber(p_S.x()) + " m ahead of the " + stance + ", more than reach.forward " +
            formatNumber(reach.forward) + " m");
  }
  if (-p_S.x() > reach.backward) {
    add(out, Kind::TooFarBackward, k, step.side, -p_S.x(), reach.backward,
        "lands " + formatNumber(-p_S.x()) + " m behind the " + stance +
            ", more than reach.backward " + formatNumber(reach.backward) + " m");
  }
  if (width < reach.width_min) {
    add(out, Kind::TooNarrow, k, step.side, width, reach.width_min,
        "lands " + formatNumber(width) + " m " + outward + stance + ", less than reach.width_min " +
            formatNumber(reach.width_min) + " m" + (width < 0.0 ? " (the feet cross)" : ""));
  }
  if (width > reach.width_max) {
    add(out, Kind::TooWide, k, step.side, width, reach.width_max,
        "lands " + formatNumber(width) + " m " + outward + stance + ", more than reach.width_max " +
            formatNumber(reach.width_max) + " m");
  }
  if (std::abs(yaw) > reach.yaw_max) {
    add(out, Kind::TooMuchYaw, k, step.side, yaw, reach.yaw_max,
        "lands turned " + formatNumber(yaw) + " rad from the " + stance +
            ", more than reach.yaw_max " + formatNumber(reach.yaw_max) + " rad");
  }
}

}  // namespace

double wallDistance(const WallLine& wall, const Eigen::Vector2d& p_W) {
  return wall.n_W.dot(p_W - wall.p_W);
}

std::vector<DefProblem> stepReachDefProblems(const StepReachDef& def) {
  std::vector<DefProblem> out;
  const struct {
    double value;
    const char* field;
  } limits[] = {{def.forward, "reach.forward"},     {def.backward, "reach.backward"},
                {def.width_min, "reach.width_min"}, {def.width_max, "reach.width_max"},
                {def.yaw_max, "reach.yaw_max"}};
  for (const auto& [value, field] : limits) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      out.push_back({field, "must be finite and >= 0, got " + formatNumber(value)});
    }
  }
  if (!(def.width_max > def.width_min)) {
    out.push_back({"reach.width_max", "must be greater than width_min " +
                                          formatNumber(def.width_min) + " m, got " +
                                          formatNumber(def.width_max)});
  }
  if (!(def.yaw_max < M_PI)) {
    out.push_back({"reach.yaw_max", "must be < pi rad, got " + formatNumber(def.yaw_max)});
  }
  return out;
}

void validateStepReachDef(const StepReachDef& def) {
  const std::vector<DefProblem> problems = stepReachDefProblems(def);
  if (!problems.empty()) {
    throw std::invalid_argument(problems.front().field + ": " + problems.front().message);
  }
}

StepReachPolygon stepReachPolygon(const StepReachDef& def, Side swing) {
  const double s = swing == Side::Left ? 1.0 : -1.0;
  StepReachPolygon poly;
  poly.A << 1.0, 0.0,
           -1.0, 0.0,
           0.0, -s,
           0.0, s;
  poly.b << def.forward, def.backward, -def.width_min, def.width_max;
  return poly;
}

StepReachPolygon stepReachPolygonWorld(const StepReachDef& def, Side swing, const SolePose2& X_WS) {
  StepReachPolygon poly = stepReachPolygon(def, swing);
  const Eigen::Matrix2d R_WS = Eigen::Rotation2Dd(X_WS.yaw).toRotationMatrix();
  poly.A = (poly.A * R_WS.transpose()).eval();
  poly.b += poly.A * X_WS.p_W;
  return poly;
}

const char* toString(FootstepViolationKind kind) {
  switch (kind) {
    case Kind::NoSteps: return "no_steps";
    case Kind::NotFinite: return "not_finite";
    case Kind::SingleSupport: return "single_support";
    case Kind::DoubleSupport: return "double_support";
    case Kind::TransferTime: return "transfer_time";
    case Kind::WallClearance: return "wall_clearance";
    case Kind::TooFarForward: return "too_far_forward";
    case Kind::TooFarBackward: return "too_far_backward";
    case Kind::TooNarrow: return "too_narrow";
    case Kind::TooWide: return "too_wide";
    case Kind::TooMuchYaw: return "too_much_yaw";
  }
  return "unknown";
}

std::vector<FootstepViolation> checkFootstepTimings(const FootstepPlan& plan) {
  std::vector<FootstepViolation> out;
  if (!std::isfinite(plan.t_start)) {
    add(out, Kind::NotFinite, kPlanStart, std::nullopt, plan.t_start, 0.0,
        "t_start " + formatNumber(plan.t_start) + " s is not finite");
  }
  // a zero transfer would make the ZMP reference jump between the feet
  const struct {
    double value;
    const char* name;
  } transfers[] = {{plan.initial_double_support, "initial_double_support"},
                   {plan.final_double_support, "final_double_support"}};
  for (const auto& [value, name] : transfers) {
    if (!(value > 0.0 && std::isfinite(value))) {
      add(out, Kind::TransferTime, kPlanStart, std::nullopt, value, 0.0,
          std::string(name) + " " + formatNumber(value) + " s must be finite and > 0");
    }
  }
  if (plan.steps.empty()) add(out, Kind::NoSteps, kPlanStart, std::nullopt, 0.0, 1.0, "has no steps");
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const Footstep& s = plan.steps[i];
    const int k = static_cast<int>(i);
    if (!(s.single_support > 0.0 && std::isfinite(s.single_support))) {
      add(out, Kind::SingleSupport, k, s.side, s.single_support, 0.0,
          "single_support " + formatNumber(s.single_support) + " s must be finite and > 0");
    }
    if (!(s.double_support >= 0.0 && std::isfinite(s.double_support))) {
      add(out, Kind::DoubleSupport, k, s.side, s.double_support, 0.0,
          "double_support " + formatNumber(s.double_support) + " s must be finite and >= 0");
    }
  }
  return out;
}

std::vector<FootstepViolation> checkFootstepPlan(const FootstepPlan& plan,
                                                 const FootstepCheckDef& def,
                                                 const std::optional<WallLine>& wall) {
  validateStepReachDef(def.reach);
  if (!(std::isfinite(def.wall_clearance) && def.wall_clearance >= 0.0)) {
    throw std::invalid_argument("wall_clearance: must be finite and >= 0, got " +
                                formatNumber(def.wall_clearance));
  }
  if (wall && !(std::abs(wall->n_W.norm() - 1.0) < 1e-9 && wall->p_W.allFinite())) {
    throw std::invalid_argument("wall: the normal n_W must be a unit vector and p_W finite");
  }
  std::vector<FootstepViolation> out = checkFootstepTimings(plan);
  SolePose2 sole[2] = {plan.start[0], plan.start[1]};
  for (Side side : {Side::Left, Side::Right}) {
    const SolePose2& X = sole[index(side)];
    if (!finitePose(X)) {
      add(out, Kind::NotFinite, kPlanStart, side, kNaN, 0.0, "the starting sole pose is not finite");
    } else if (wall) {
      checkWall(out, *wall, def.wall_clearance, kPlanStart, side, X);
    }
  }
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const Footstep& step = plan.steps[i];
    const int k = static_cast<int>(i);
    const SolePose2& stance = sole[index(otherSide(step.side))];
    if (!finitePose(step.target)) {
      add(out, Kind::NotFinite, k, step.side, kNaN, 0.0, "the target pose is not finite");
    } else {
      if (wall) checkWall(out, *wall, def.wall_clearance, k, step.side, step.target);
      if (finitePose(stance)) checkReach(out, def.reach, k, step, stance);
    }
    sole[index(step.side)] = step.target;
  }
  return out;
}

void requireValidFootstepPlan(const FootstepPlan& plan, const FootstepCheckDef& def,
                              const std::optional<WallLine>& wall) {
  const std::vector<FootstepViolation> found = checkFootstepPlan(plan, def, wall);
  if (found.empty()) return;
  std::string message = found.front().message;
  if (found.size() > 1) message += " (and " + std::to_string(found.size() - 1) + " more)";
  throw std::invalid_argument(message);
}

std::string formatNumber(double x) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0.0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", x);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

}  // namespace pushsim::control
