#pragma once
// The linearization poses of the walking controller's gain library (thesis sec. 4.3): per
// contact state `poses_per_contact` postures of the robot's own standing posture, reached by
// weightShiftPosture (the soles kept, the upper body held, the CoM moved):
//   double support  the CoM at n lateral positions, evenly from double_support_lean of the way
//                   to the right sole to as far towards the left (n = 1: the posture itself),
//                   the load shared as the CoM puts it; at the posture's stance and, with
//                   plan_stances, at every other double-support stance of the walking plan
//                   (feet staggered by a step forward or back, or wider apart: the sets move
//                   by ||dK|| ~ 830 for a 0.2 m stagger, as much as between contact states);
//                   the relative yaw of turning stances is not posed;
//   one foot        the CoM single_support_lean of the lateral way to the stance sole (n > 1:
//                   from 0.8 to 1.2 times that, at most the sole itself), the other sole lifted
//                   to the swing height, where the gait spends most of its swing.
#include <vector>

#include "control/controller/controller.hpp"
#include "control/controller/gain_library.hpp"
#include "control/controller/walking_params.hpp"

namespace pushsim::control {

/// @throws std::invalid_argument if the context's posture is not in double support or a pose
///   cannot be reached (naming it).
std::vector<GainPoseDef> walkingGainPoses(const ControllerContext& ctx, const WalkingControlDef& def);

}  // namespace pushsim::control
