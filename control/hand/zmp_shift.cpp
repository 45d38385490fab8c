#include "control/hand/zmp_shift.hpp"


namespace pushsim::control {

Eigen::Vector2d zmpLipm(const HandDef& def, const ComState& com) {
  return com.p_WCom.head<2>() - (com.p_WCom.z() / def.gravity) * com.a_WCom_xy;
}

Eigen::Vector2d zmpShift(const HandDef& def, const ComState& com, const Eigen::Vector3d& p_WC,
                         const Eigen::Vector3d& f_W) {
  const Eigen::Vector2d a = zmpLipm(def, com);
  const double feet_load = def.mass * def.gravity - f_W.z();
  return (p_WC.z() * f_W.head<2>() + (a - p_WC.head<2>()) * f_W.z()) / feet_load;
}

ForceLine forceLine(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                    const Eigen::Vector3d& p_WC) {
  const Eigen::Vector2d a = zmpLipm(def, com);
  const double inv_pz = 1.0 / p_WC.z();
  const double mg = def.mass * def.gravity;
  ForceLine line;
  line.u_W << mg * dZ.x() * inv_pz, mg * dZ.y() * inv_pz, 0.0;
  line.v_W << (p_WC.x() - a.x() - dZ.x()) * inv_pz, (p_WC.y() - a.y() - dZ.y()) * inv_pz, 1.0;
  return line;
}

}  // namespace pushsim::control
