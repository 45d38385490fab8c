#pragma once
// The `gait:` section of a scenario: a walk as control::GaitDef, validated with the node's
// file:line:col and key path like the rest of the loader, and the footstep plan it gives for
// the robot's starting feet and the wall.
//
// Schema (every key but `pattern` and the step count is optional; defaults in brackets):
//
//   gait:
//     pattern: forward       # in_place | forward | backward | sideways_left | sideways_right
//                            # | turn_left | turn_right | list
//     steps: 5               # footsteps in the plan, the closing one included (>= 1; even for
//                            # sideways and turning, which go in pairs)
//     distance: 1.0          # [m] forward, backward, sideways: instead of steps; split into
//                            # the fewest equal steps no longer than step_length
//     step_length: 0.25      # [m] forward, backward, sideways [0.1]: footprint to footprint
//                            # along the walk (sideways: per pair of steps)
//     step_width: 0.2        # [m] all but in_place and list [the lateral distance between
//                            # the starting soles]: the squared-up stance width
//     turn: 0.2              # [rad] turn_*: each step turns its foot by this, so the stance
//                            # turns steps / 2 * turn [0.2]
//     turn_radius: 0.0       # [m] turn_*: the turning centre's distance from the stance
//                            # midpoint, on the inner side; 0 turns on the spot [0]
//     first_foot: auto       # auto | left | right; not for list [auto: the leading side for
//                            # sideways and turning, left otherwise]
//     single_support: 1.0    # [s] > 0 [1.0]
//     double_support: 0.1    # [s] >= 0 [0.1]
//     start: 1.0             # [s] >= 0, when the weight starts to shift [1.0]
//     initial_double_support: 1.0  # [s] > 0 [1.0]
//     final_double_support: 1.0    # [s] > 0 [1.0]
//     wall_clearance: 0.35   # [m] >= 0, least distance of every sole from the wall's face
//     lift: true             # in_place: false keeps both feet down and moves only the
//                            # weight, foot to foot on the same timeline [true]
//     reach:                 # where a step may land from the stance sole (control::StepReachDef)
//       forward: 0.35        # [m]
//       backward: 0.25       # [m]
//       width_min: 0.14      # [m]
//       width_max: 0.45      # [m]
//       yaw_max: 0.6         # [rad]
//
// With `pattern: list`, `steps` is the list itself, each step in the start frame (origin
// midway between the starting soles, x along their mean heading, y to the left: the world
// frame for a robot standing at the origin facing +x):
//
//     steps:
//       - {side: left, x: 0.2, y: 0.1, yaw: 0.0, single_support: 1.0, double_support: 0.1}
//
// where side, x and y [m] are required, yaw [rad] defaults to 0 and the two times to the
// section's. A key that the pattern does not use is an error, as is an unknown key.
#include <Eigen/Core>
#include <optional>

#include "control/walking/gait_def.hpp"
#include "engine/scenario/yaml_reader.hpp"
#include "engine/world/world_def.hpp"

namespace pushsim::engine {

/// Reads a gait section. @throws ScenarioError naming file:line:col and the key.
control::GaitDef loadGaitSection(const YamlNode& gait);

/// The face of the box wall that looks towards p_W (e.g. the robot's start), as a line on the
/// ground with its normal into the free side; none when the wall is disabled.
std::optional<control::WallLine> wallLineFacing(const WallDef& wall, const Eigen::Vector2d& p_W);

/// The plan of a loaded gait section for the robot standing on `start` (left, right), checked
/// for reach, timing and wall clearance (when there is a wall).
/// @throws ScenarioError at the gait node (a list: at the offending step's node) whose message
/// names the step: "s.yaml:9:7: gait.steps[1]: step 1 (right): lands 0.5 m ahead of ...".
control::FootstepPlan makeScenarioFootstepPlan(const YamlNode& gait, const control::GaitDef& def,
                                               const control::SolePose2 start[2],
                                               const std::optional<control::WallLine>& wall);

}  // namespace pushsim::engine
