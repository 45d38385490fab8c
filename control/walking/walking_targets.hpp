#pragma once
// The walking layers' wishes at one instant, as whole-body IK targets (thesis Fig. 4.4):
//   - each standing sole where it really stands (its measured landing pose), at rest;
//   - the swing sole on its trajectory (swing_trajectory.hpp) from where it lifted off to the
//     plan's target, timed from its real lift-off;
//   - the CoM from the preview controller, at the constant height of the cart-table model;
//   - the base level as in the posture, turned to the mean heading of the two soles, so that
//     a turning walk turns the pelvis with the feet.
#include <Eigen/Geometry>

#include "control/walking/footstep_plan.hpp"
#include "control/walking/swing_retarget.hpp"
#include "control/walking/swing_trajectory.hpp"
#include "control/walking/walking_phase.hpp"
#include "control/walking/whole_body_ik.hpp"
#include "control/walking/zmp_preview.hpp"

namespace pushsim::control {

struct WalkingTargetsDef {
  double com_height = 0.78;  // the CoM's height above the ground [m]
  SwingDef swing;
  // the base's orientation in the posture with its heading removed: roll and pitch [-]
  Eigen::Quaterniond quat_BaseLevel = Eigen::Quaterniond::Identity();
};

/// Fills `out`; with one foot swinging also `swing` (else it is left alone). A re-planned swing
/// (swing_retarget.hpp) replaces the swing's horizontal motion. No allocation.
void walkingTargets(const WalkingTargetsDef& def, const FootstepPlan& plan,
                    const WalkingPhaseState& phase, const ComZmp2& com, double t,
                    WholeBodyTargets& out, SwingReference& swing,
                    const SwingRetarget* retarget = nullptr);

/// The orientation q with its rotation about world z removed (the yaw of its x axis).
Eigen::Quaterniond withoutHeading(const Eigen::Quaterniond& q);

}  // namespace pushsim::control
