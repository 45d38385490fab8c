#pragma once
// Is a footstep plan one the robot can walk? Kinematic reach of every step from the stance
// foot, clearance from the wall (thesis sec. 5.4.2: footsteps at least 0.35 m from it), and
// sane timings. The checks return their findings as data; a throwing wrapper is for callers
// that only accept valid plans.
//
// The reach region is also published as half-planes A p <= b in the stance sole's frame, the
// form in which the footstep MPC (CONTROL_NOTES sec. 5.2) uses the same kinematic polygon
// as linear constraints on the next footstep.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "control/walking/footstep_plan.hpp"

namespace pushsim::control {

/// The wall's face as a line on the ground.
struct WallLine {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  // a point on the face [m]
  Eigen::Vector2d n_W = Eigen::Vector2d::UnitY(); // unit normal out of the wall, into the free
                                                  // side [-]
};

/// The signed distance of p_W from the wall's face, positive on the free side [m].
double wallDistance(const WallLine& wall, const Eigen::Vector2d& p_W);

/// Where a swing sole may land, in the frame of the stance sole S, for a left swing foot
/// (a right one is mirrored: y -> -y). Defaults: our humanoid (docs/humanoid.md): legs 0.70 m
/// long, hips 0.20 m apart, soles 0.10 m wide, so two soles side by side need more than
/// 0.10 m between their origins; 0.14 m leaves 0.04 m of air.
struct StepReachDef {
  double forward = 0.35;    // furthest landing ahead of the stance sole, x_S <= forward [m]
  double backward = 0.25;   // furthest landing behind it, -x_S <= backward [m]
  double width_min = 0.14;  // least width to the outside, y_S >= width_min (left swing) [m]
  double width_max = 0.45;  // largest width, y_S <= width_max (left swing) [m]
  double yaw_max = 0.6;     // largest |yaw of the swing sole - yaw of S| [rad]
};

/// A bad field of a Def struct: which field (spelled as its scenario key) and why.
struct DefProblem {
  std::string field;    // "reach.width_max", "steps[2].single_support"
  std::string message;  // "must be greater than width_min 0.14 m, got 0.1"
};

/// The problems of a reach def: a limit negative or not finite, width_max <= width_min, or
/// yaw_max >= pi. Fields are named "reach.<member>".
std::vector<DefProblem> stepReachDefProblems(const StepReachDef& def);

/// @throws std::invalid_argument "field: message" for the first problem, if any.
void validateStepReachDef(const StepReachDef& def);

/// The reach polygon as half-planes A p_S <= b: rows x <= forward, -x <= backward,
/// -s y <= -width_min, s y <= width_max, with s = +1 for a left swing sole, -1 for a right
/// one. The yaw limit is not a half-plane in position and stays separate.
struct StepReachPolygon {
  Eigen::Matrix<double, 4, 2> A;
  Eigen::Vector4d b;
};

/// The polygon for the swing foot `swing`, in the stance sole's frame.
StepReachPolygon stepReachPolygon(const StepReachDef& def, Side swing);

/// The same polygon in world coordinates for a stance sole at X_WS: p_S = R^T (p_W - p_WS),
/// so A_W = A R^T and b_W = b + A R^T p_WS.
StepReachPolygon stepReachPolygonWorld(const StepReachDef& def, Side swing, const SolePose2& X_WS);

struct FootstepCheckDef {
  double wall_clearance = 0.35;  // least distance of a sole origin from the wall's face [m]
  StepReachDef reach;
};

enum class FootstepViolationKind {
  NoSteps,             // the plan has no step
  NotFinite,           // a pose or time is NaN or infinite
  SingleSupport,       // single_support <= 0
  DoubleSupport,       // double_support < 0
  TransferTime,        // initial or final double support <= 0
  WallClearance,       // a sole closer to the wall than wall_clearance (or behind its face)
  TooFarForward,       // x_S > reach.forward
  TooFarBackward,      // -x_S > reach.backward
  TooNarrow,           // width < reach.width_min (negative: the feet cross)
  TooWide,             // width > reach.width_max
  TooMuchYaw,          // |relative yaw| > reach.yaw_max
};

const char* toString(FootstepViolationKind kind);

/// `step` for a finding about the starting feet or the plan as a whole.
inline constexpr int kPlanStart = -1;

struct FootstepViolation {
  FootstepViolationKind kind = FootstepViolationKind::NoSteps;
  int step = kPlanStart;             // index into plan.steps, or kPlanStart
  std::optional<Side> side;          // the foot concerned, when one is
  double value = 0.0;                // the offending number [m], [rad] or [s]
  double limit = 0.0;                // the limit it breaks, same unit
  std::string message;               // "step 3 (left): lands 0.31 m from the wall's face, ..."
};

/// The timing findings alone: finite t_start, initial and final double support > 0, each
/// step's single_support > 0 and double_support >= 0, and at least one step.
std::vector<FootstepViolation> checkFootstepTimings(const FootstepPlan& plan);

/// Every finding, in plan order: timings, finite poses, the start feet's and every target's
/// wall clearance (when a wall is given), and each step's reach from the stance sole at that
/// moment (the other foot, wherever its last step put it).
/// @throws std::invalid_argument when def is invalid or the wall's normal is not unit length.
std::vector<FootstepViolation> checkFootstepPlan(const FootstepPlan& plan,
                                                 const FootstepCheckDef& def,
                                                 const std::optional<WallLine>& wall);

/// @throws std::invalid_argument with the first finding's message when there is any.
void requireValidFootstepPlan(const FootstepPlan& plan, const FootstepCheckDef& def,
                              const std::optional<WallLine>& wall);

/// A number for messages: at most 4 decimals, trailing zeros dropped ("0.31", "1", "-0.125").
std::string formatNumber(double x);

}  // namespace pushsim::control
