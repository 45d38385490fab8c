#pragma once
// The box two standing soles make, in the frame midway between them: what the footstep MPC
// bounds a double support's ZMP by, and what the standing recovery checks the DCM against.
#include <Eigen/Core>

#include "control/walking/sole_pose.hpp"

namespace pushsim::control {

struct StanceBox {
  SolePose2 frame;  // B: midway between the soles (mean position), their mean heading
  // in B: x the intersection of the two rectangles' x ranges (collapsed to its middle when
  // the soles are staggered by more than a sole), y the union of their y ranges [m]
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
  double y_centre[2] = {0.0, 0.0};  // y of each rectangle's centre in B, left and right [m]
};

/// The box of soles[0] (left) and soles[1] (right), each with the rectangle `sole` scaled by
/// `scale` about its centre. For soles side by side at one heading it is their convex hull.
/// No allocation.
StanceBox stanceBox(const SolePose2 soles[2], const SoleRectangle& sole, double scale);

/// Whether p_W lies inside the box scaled by `scale` about its centre.
bool insideStanceBox(const StanceBox& box, const Eigen::Vector2d& p_W, double scale);

}  // namespace pushsim::control
