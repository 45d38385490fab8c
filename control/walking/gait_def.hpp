#pragma once
// The scenario's gait section as data: which walk, how many steps, how long each phase lasts
// and what the robot can reach. makeFootstepPlan turns it into a FootstepPlan for the feet the
// robot starts on. engine/scenario/gait_section.hpp reads it from YAML with the same field
// names; the problems below name fields by those keys so that the loader can point at them.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/walking/footstep_checks.hpp"
#include "control/walking/footstep_plan.hpp"

namespace pushsim::control {

enum class GaitPattern {
  InPlace,        // steps in place: each foot lands where it is
  Forward,        // walkStraight along +x of the start frame
  Backward,       // walkStraight along -x
  SidewaysLeft,   // walkSideways towards +y
  SidewaysRight,  // walkSideways towards -y
  TurnLeft,       // walkTurning, counter-clockwise seen from above
  TurnRight,      // walkTurning, clockwise
  List,           // explicit steps
};

/// "in_place", "forward", "backward", "sideways_left", "sideways_right", "turn_left",
/// "turn_right", "list".
const char* toString(GaitPattern p);
std::optional<GaitPattern> parseGaitPattern(std::string_view name);

enum class FirstFoot { Auto, Left, Right };
const char* toString(FirstFoot f);  // "auto", "left", "right"
std::optional<FirstFoot> parseFirstFoot(std::string_view name);

/// One step of an explicit list, in the start frame (origin midway between the starting
/// soles, x along their mean heading: the world frame when the robot stands at the origin
/// facing +x, as in the shipped scenarios).
struct GaitListStep {
  Side side = Side::Left;
  SolePose2 target_Start;                // landing pose of the sole, start frame
  std::optional<double> single_support;  // [s]; default: the gait's
  std::optional<double> double_support;  // [s]; default: the gait's
};

struct GaitDef {
  GaitPattern pattern = GaitPattern::InPlace;
  int steps = 4;                    // footsteps in the plan, the closing one included
  std::optional<double> distance;   // [m] forward, backward, sideways: replaces steps; the
                                    // fewest equal steps no longer than step_length
  double step_length = 0.1;         // [m] forward, backward, sideways: advance per step
                                    // (sideways: per pair)
  std::optional<double> step_width; // [m] squared-up stance width; default: the start's
  double turn = 0.2;                // [rad] turning: the yaw of each step (> 0; the pattern
                                    // gives the direction)
  double turn_radius = 0.0;         // [m] turning: centre from the stance midpoint, inner side
  double single_support = 1.0;      // [s] thesis walking timing
  double double_support = 0.1;      // [s]
  double start = 1.0;               // [s] t_start: stand still this long to settle first
  double initial_double_support = 1.0;  // [s]
  double final_double_support = 1.0;    // [s]
  FirstFoot first_foot = FirstFoot::Auto;  // auto: left, or the leading side for sideways
                                           // and turning
  double wall_clearance = 0.35;     // [m] thesis sec. 5.4.2
  bool lift = true;                 // in_place only: false shifts the weight without steps
  std::vector<GaitListStep> list;   // pattern List only
  StepReachDef reach;
};

inline GaitDef defaultGaitDef() { return GaitDef{}; }

/// Every problem of the def, in field order; fields named by their scenario keys
/// ("step_length", "steps[2].double_support", "reach.width_min").
std::vector<DefProblem> gaitDefProblems(const GaitDef& def);

/// @throws std::invalid_argument "field: message" for the first problem, if any.
void validateGaitDef(const GaitDef& def);

/// The foot that steps first: first_foot, or for auto the leading side of a sideways or
/// turning walk (the stance opens first) and left otherwise. List: the first listed side.
Side firstFoot(const GaitDef& def);

/// The number of footsteps the def generates (from distance when it is set).
int gaitStepCount(const GaitDef& def);

/// The plan of the def for the robot standing on `start` (left, right).
/// @throws std::invalid_argument when the def is invalid (validateGaitDef). The plan is not
/// checked for reach or the wall: see checkFootstepPlan and footstepCheckDef.
FootstepPlan makeFootstepPlan(const GaitDef& def, const SolePose2 start[2]);

/// The check def of a gait: its wall clearance and reach.
FootstepCheckDef footstepCheckDef(const GaitDef& def);

}  // namespace pushsim::control
