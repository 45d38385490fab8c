#include "control/walking/walking_targets.hpp"

#include <cmath>

namespace pushsim::control {

Eigen::Quaterniond withoutHeading(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  const double yaw = std::atan2(x.y(), x.x());
  return Eigen::Quaterniond(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ())) * q;
}

void walkingTargets(const WalkingTargetsDef& def, const FootstepPlan& plan,
                    const WalkingPhaseState& phase, const ComZmp2& com, double t,
                    WholeBodyTargets& out, SwingReference& swing, const SwingRetarget* retarget) {
  double yaw[2], yaw_rate[2] = {0.0, 0.0}, yaw_acc[2] = {0.0, 0.0};
  for (int s = 0; s < 2; ++s) {
    out.X_WSole[s] = phase.stance[s].isometry();
    out.V_WSole[s].setZero();
    out.A_WSole[s].setZero();
    yaw[s] = phase.stance[s].yaw;
  }
  if (phase.support != SupportState::Double) {
    const Side side = swingFoot(phase.support);
    const int s = index(side);
    const Footstep& step = plan.steps[static_cast<size_t>(phase.swing_step)];
    swing = swingReference(def.swing, phase.stance[s], step.target, step.single_support,
                           t - phase.t_liftoff);
    if (retarget != nullptr) applySwingRetarget(*retarget, t - phase.t_liftoff, swing);
    out.X_WSole[s] = swing.isometry();
    out.V_WSole[s] << swing.v_W, swing.w_W();
    out.A_WSole[s] << swing.a_W, swing.dw_W();
    yaw[s] = swing.yaw;
    yaw_rate[s] = swing.yaw_rate;
    yaw_acc[s] = swing.yaw_acc;
  }
  out.p_WCom << com.p_WCom, def.com_height;
  out.v_WCom << com.v_WCom, 0.0;
  out.a_WCom << com.a_WCom, 0.0;
  // the pelvis heads midway between the soles, the short way round
  const double heading = yaw[0] + 0.5 * wrapAngle(yaw[1] - yaw[0]);
  out.quat_WBase = Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ())) * def.quat_BaseLevel;
  out.w_WBase = Eigen::Vector3d(0.0, 0.0, 0.5 * (yaw_rate[0] + yaw_rate[1]));
  out.dw_WBase = Eigen::Vector3d(0.0, 0.0, 0.5 * (yaw_acc[0] + yaw_acc[1]));
}

}  // namespace pushsim::control
