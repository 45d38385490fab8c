#pragma once
// Footstep plans as data (thesis ch. 4): where each foot lands and how long each phase lasts,
// and the plain functions that generate the usual walks from the robot's starting feet.
//
// A plan reads as a sequence in time:
//   stand (double support) until t_start
//   initial_double_support: the weight shifts onto the first stance foot
//   for each step k: steps[k].side swings for single_support and lands at steps[k].target,
//                    then double_support of double support
//   final_double_support: the weight recentres between the feet
//   stand (double support) for ever after
//
// The generated walks all work in the *start frame*: its origin is midway between the two
// starting soles and its x axis is their mean heading (y to the left). A stance pose M in
// that frame places the left sole at M + (0, +width/2) and the right sole at M + (0, -width/2),
// both with M's heading: that is a squared-up stance.
#include <vector>

#include "control/walking/sole_pose.hpp"

namespace pushsim::control {

/// One step: the foot `side` lifts off, swings for `single_support` and lands with its sole
/// at `target`; `double_support` of double support follows.
struct Footstep {
  Side side = Side::Left;
  SolePose2 target;             // the landing pose of the swing sole, world
  double single_support = 1.0;  // swing duration, > 0 [s]
  double double_support = 0.1;  // both feet down after touchdown, >= 0 [s]
};

struct FootstepPlan {
  SolePose2 start[2];                   // soles before the first step, indexed by index(Side)
  double t_start = 0.0;                 // the weight starts shifting [s]
  double initial_double_support = 1.0;  // shift onto the first stance foot, > 0 [s]
  double final_double_support = 1.0;    // recentre after the last step, > 0 [s]
  std::vector<Footstep> steps;
  // false: the feet stay on the ground and only the weight moves from foot to foot, on the
  // same timeline (thesis Table 4.1's side-to-side ZMP without contact switching)
  bool lift_feet = true;
};

/// The timing every generated step shares (thesis walking: 1.0 s single, 0.1 s double).
struct GaitTiming {
  double single_support = 1.0;          // [s]
  double double_support = 0.1;          // [s]
  double t_start = 0.0;                 // [s]
  double initial_double_support = 1.0;  // [s]
  double final_double_support = 1.0;    // [s]
};

/// The start frame of a pair of soles: origin midway between them, heading their mean yaw.
SolePose2 startFrame(const SolePose2 start[2]);

/// The distance between the soles across the start frame, i.e. the stance width [m]
/// (0.20 m in our humanoid's stand posture).
double stanceWidth(const SolePose2 start[2]);

/// The sole of `side` in the squared-up stance M with the given width [m].
SolePose2 squaredSole(const SolePose2& M, Side side, double width);

/// The soles after the plan's last step (the start soles if it has none).
void finalSoles(const FootstepPlan& plan, SolePose2 out[2]);

/// The time the final double support ends, after which the robot stands [s].
double planEndTime(const FootstepPlan& plan);

/// `steps` steps in place, alternating from `first`: each foot lands where it lifted off.
/// @throws std::invalid_argument when steps < 1.
FootstepPlan walkInPlace(const SolePose2 start[2], int steps, Side first, const GaitTiming& timing);

/// Straight walking along the start frame's x axis, alternating from `first`: step k
/// (1-based) lands squared-up at k * step_length, and the last step closes the stance beside
/// the previous one, so the walk covers (steps - 1) * step_length. step_length < 0 walks
/// backward. @throws std::invalid_argument when steps < 1 or step_width <= 0.
FootstepPlan walkStraight(const SolePose2 start[2], int steps, double step_length,
                          double step_width, Side first, const GaitTiming& timing);

/// Sideways walking towards `toward` in pairs: the first foot steps by step_length (> 0) along
/// the start frame's y axis, the other follows to step_width; `steps` (even) steps cover
/// steps / 2 * step_length. With first == toward the stance opens first (the usual gait).
/// @throws std::invalid_argument when steps is not a positive even number, or lengths <= 0.
FootstepPlan walkSideways(const SolePose2 start[2], int steps, double step_length,
                          double step_width, Side toward, Side first, const GaitTiming& timing);

/// Turning in pairs: the stance rotates by `turn` [rad] (> 0 turns left, < 0 right) per pair
/// of steps about a turning centre `turn_radius` [m] (>= 0) from the start frame's origin on
/// the inner side; each step turns its foot by `turn`, and after every pair the feet stand
/// squared-up step_width apart. turn_radius 0 turns on the spot. `steps` must be even; the
/// stance turns by steps / 2 * turn in all.
/// @throws std::invalid_argument when steps is not a positive even number, |turn| >= pi,
/// turn_radius < 0 or step_width <= 0.
FootstepPlan walkTurning(const SolePose2 start[2], int steps, double turn, double turn_radius,
                         double step_width, Side first, const GaitTiming& timing);

/// A plan of explicit steps (their own timings kept), started at timing.t_start with the
/// timing's initial and final double supports. @throws std::invalid_argument when empty.
FootstepPlan explicitFootstepPlan(const SolePose2 start[2], std::vector<Footstep> steps,
                                  const GaitTiming& timing);

}  // namespace pushsim::control
