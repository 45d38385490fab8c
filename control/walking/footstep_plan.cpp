#include "control/walking/footstep_plan.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

FootstepPlan emptyPlan(const SolePose2 start[2], const GaitTiming& timing) {
  FootstepPlan plan;
  plan.start[0] = start[0];
  plan.start[1] = start[1];
  plan.t_start = timing.t_start;
  plan.initial_double_support = timing.initial_double_support;
  plan.final_double_support = timing.final_double_support;
  return plan;
}

void addStep(FootstepPlan& plan, Side side, const SolePose2& target, const GaitTiming& timing) {
  plan.steps.push_back({side, target, timing.single_support, timing.double_support});
}

// M moved by d along its own axes (x forward, y left) [m]
SolePose2 moved(const SolePose2& M, const Eigen::Vector2d& d_M) {
  return {M.toWorld(d_M), M.yaw};
}

void requirePositive(double value, const char* what) {
  if (!(value > 0.0)) throw std::invalid_argument(std::string(what) + " must be > 0");
}

void requireEvenSteps(int steps, const char* walk) {
  if (steps < 2 || steps % 2 != 0) {
    throw std::invalid_argument(std::string(walk) +
                                " walking goes in pairs of steps: steps must be a positive even "
                                "number, got " + std::to_string(steps));
  }
}

}  // namespace

SolePose2 startFrame(const SolePose2 start[2]) {
  const SolePose2& l = start[index(Side::Left)];
  const SolePose2& r = start[index(Side::Right)];
  // the mean heading on the circle: half the wrapped difference from the left heading
  return {0.5 * (l.p_W + r.p_W), wrapAngle(l.yaw + 0.5 * wrapAngle(r.yaw - l.yaw))};
}

double stanceWidth(const SolePose2 start[2]) {
  const SolePose2 M = startFrame(start);
  return M.toSole(start[index(Side::Left)].p_W).y() - M.toSole(start[index(Side::Right)].p_W).y();
}

SolePose2 squaredSole(const SolePose2& M, Side side, double width) {
  const double y = side == Side::Left ? 0.5 * width : -0.5 * width;
  return moved(M, Eigen::Vector2d(0.0, y));
}

void finalSoles(const FootstepPlan& plan, SolePose2 out[2]) {
  out[0] = plan.start[0];
  out[1] = plan.start[1];
  for (const Footstep& s : plan.steps) out[index(s.side)] = s.target;
}

double planEndTime(const FootstepPlan& plan) {
  double t = plan.t_start + plan.initial_double_support;
  for (const Footstep& s : plan.steps) t += s.single_support + s.double_support;
  return t + plan.final_double_support;
}

FootstepPlan walkInPlace(const SolePose2 start[2], int steps, Side first, const GaitTiming& timing) {
  if (steps < 1) throw std::invalid_argument("walking in place needs steps >= 1");
  FootstepPlan plan = emptyPlan(start, timing);
  Side side = first;
  for (int k = 0; k < steps; ++k, side = otherSide(side)) {
    addStep(plan, side, start[index(side)], timing);
  }
  return plan;
}

FootstepPlan walkStraight(const SolePose2 start[2], int steps, double step_length,
                          double step_width, Side first, const GaitTiming& timing) {
  if (steps < 1) throw std::invalid_argument("straight walking needs steps >= 1");
  if (!std::isfinite(step_length)) throw std::invalid_argument("step_length must be finite");
  requirePositive(step_width, "step_width");
  FootstepPlan plan = emptyPlan(start, timing);
  const SolePose2 M0 = startFrame(start);
  Side side = first;
  for (int k = 1; k <= steps; ++k, side = otherSide(side)) {
    // the last step closes the stance beside the one before it
    const int advance = k < steps ? k : steps - 1;
    const SolePose2 M = moved(M0, Eigen::Vector2d(advance * step_length, 0.0));
    addStep(plan, side, squaredSole(M, side, step_width), timing);
  }
  return plan;
}

FootstepPlan walkSideways(const SolePose2 start[2], int steps, double step_length,
                          double step_width, Side toward, Side first, const GaitTiming& timing) {
  requireEvenSteps(steps, "sideways");
  requirePositive(step_length, "step_length");
  requirePositive(step_width, "step_width");
  FootstepPlan plan = emptyPlan(start, timing);
  const SolePose2 M0 = startFrame(start);
  const double dy = toward == Side::Left ? step_length : -step_length;
  for (int pair = 1; pair <= steps / 2; ++pair) {
    const SolePose2 M = moved(M0, Eigen::Vector2d(0.0, pair * dy));
    addStep(plan, first, squaredSole(M, first, step_width), timing);
    addStep(plan, otherSide(first), squaredSole(M, otherSide(first), step_width), timing);
  }
  return plan;
}

FootstepPlan walkTurning(const SolePose2 start[2], int steps, double turn, double turn_radius,
                         double step_width, Side first, const GaitTiming& timing) {
  requireEvenSteps(steps, "turning");
  if (!(std::abs(turn) < M_PI)) throw std::invalid_argument("turn must be within (-pi, pi) rad");
  if (!(turn_radius >= 0.0)) throw std::invalid_argument("turn_radius must be >= 0");
  requirePositive(step_width, "step_width");
  FootstepPlan plan = emptyPlan(start, timing);
  const SolePose2 M0 = startFrame(start);
  // the centre lies on the inner side: left of the start frame for a left turn
  const Eigen::Vector2d c_W =
      M0.toWorld(Eigen::Vector2d(0.0, turn >= 0.0 ? turn_radius : -turn_radius));
  for (int pair = 1; pair <= steps / 2; ++pair) {
    const double angle = pair * turn;
    const SolePose2 M{c_W + Eigen::Rotation2Dd(angle) * (M0.p_W - c_W), wrapAngle(M0.yaw + angle)};
    addStep(plan, first, squaredSole(M, first, step_width), timing);
    addStep(plan, otherSide(first), squaredSole(M, otherSide(first), step_width), timing);
  }
  return plan;
}

FootstepPlan explicitFootstepPlan(const SolePose2 start[2], std::vector<Footstep> steps,
                                  const GaitTiming& timing) {
  if (steps.empty()) throw std::invalid_argument("an explicit footstep plan needs a step");
  FootstepPlan plan = emptyPlan(start, timing);
  plan.steps = std::move(steps);
  return plan;
}

}  // namespace pushsim::control
