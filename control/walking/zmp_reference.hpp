#pragma once
// The ZMP reference of a gait timeline (thesis sec. 4.3, eq. 4.3; the preview controller's
// p_ref of CONTROL_NOTES sec. 5.1): in single support it rests at a fixed point of the stance
// sole; in double support it moves from the point of the foot the weight leaves to the point
// of the foot it goes to (or the midpoint between the feet for the initial shift, the final
// recentring and standing), along a transfer shape with zero slope at both ends, so the
// reference is C1 in time (C2 with the quintic) wherever the double supports last > 0 s.
// A zero-length double support is an instant: there the reference jumps between the feet.
#include <Eigen/Core>

#include "control/walking/gait_timeline.hpp"

namespace pushsim::control {

/// The shape s -> sigma(s) of a transfer, s in [0, 1], sigma(0) = 0, sigma(1) = 1,
/// sigma'(0) = sigma'(1) = 0.
enum class ZmpTransfer {
  Smoothstep,  // 3 s^2 - 2 s^3: C1
  Quintic,     // 10 s^3 - 15 s^4 + 6 s^5: C2, the CoM jerk the preview asks for stays finite
};

struct ZmpReferenceDef {
  // The ZMP's resting point in the left stance sole's frame; the right sole uses (x, -y), so
  // a non-zero y means the same side (in or out) for both feet [m]. Our humanoid's sole spans
  // x -0.07..0.15 from the ankle (centre 0.04) and y +-0.05. Its stand posture keeps the CoM
  // over the ankles (x = 0), which the sole's centre would move 0.04 m away from: 0.02 is in
  // between, so the first weight shift needs little forward motion, while the point keeps
  // 0.09 m to the heel edge, 0.13 m to the toe and 0.05 m to the sides.
  Eigen::Vector2d p_SZmp = Eigen::Vector2d(0.02, 0.0);
  ZmpTransfer transfer = ZmpTransfer::Quintic;
};

/// Validate once where the def is made; the evaluations below do not check it again.
/// @throws std::invalid_argument when p_SZmp is not finite or lies outside `sole`.
void validateZmpReferenceDef(const ZmpReferenceDef& def, const SoleRectangle& sole = SoleRectangle{});

/// sigma(s) and its slope d sigma / d s, for s clamped to [0, 1].
double transferShape(ZmpTransfer shape, double s);
double transferSlope(ZmpTransfer shape, double s);

/// The ZMP's resting point of a sole of `side` at X_WS, world [m].
Eigen::Vector2d zmpPoint(const ZmpReferenceDef& def, const SolePose2& X_WS, Side side);

/// The reference point of weight `w` with the soles `sole` (left, right): a foot's resting
/// point, or the midpoint of the two for Both [m].
Eigen::Vector2d zmpPointOf(const ZmpReferenceDef& def, const SolePose2 sole[2], WeightBearing w);

/// The reference at t, world [m].
Eigen::Vector2d zmpReferenceAt(const GaitTimeline& timeline, const ZmpReferenceDef& def, double t);

/// Its time derivative at t [m/s] (the right-hand limit at a jump).
Eigen::Vector2d zmpReferenceRateAt(const GaitTimeline& timeline, const ZmpReferenceDef& def,
                                   double t);

/// Fills column j of out with the reference at t0 + j T, j = 0..cols-1 (the preview window).
/// Walks the phases forward instead of searching per column, and allocates nothing; the
/// columns equal zmpReferenceAt at the same times exactly. @pre T > 0.
void zmpReferenceWindow(const GaitTimeline& timeline, const ZmpReferenceDef& def, double t0,
                        double T, Eigen::Ref<Eigen::Matrix2Xd> out);

}  // namespace pushsim::control
