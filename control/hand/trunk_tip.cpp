#include "control/hand/trunk_tip.hpp"

#include <algorithm>
#include <cmath>

#include "control/model/kinematics.hpp"

namespace pushsim::control {

TrunkTip trunkTip(const Model& model, const Data& data, int trunk_frame, const Eigen::VectorXd& v,
                  const Eigen::Vector3d& normal_W) {
  TrunkTip out;
  const Eigen::Vector3d n_xy(normal_W.x(), normal_W.y(), 0.0);
  if (n_xy.norm() < 1e-9) return out;
  const Eigen::Vector3d n = n_xy.normalized();
  // the base's angular velocity, its own axes (J_W's base block is R_WB), and each joint's
  // axis times its rate inwards of the trunk's body
  Eigen::Vector3d w_WTrunk = data.X_WB[0].linear() * v.segment<3>(3);
  for (int b = model.frames[static_cast<std::size_t>(trunk_frame)].body; b > 0;
       b = model.bodies[static_cast<std::size_t>(b)].parent) {
    const int k = model.bodies[static_cast<std::size_t>(b)].idx_v;
    w_WTrunk += data.J_W.col(k).tail<3>() * v[k];
  }
  const Eigen::Vector3d z_trunk = framePlacement(model, data, trunk_frame).linear().col(2);
  out.angle = std::asin(std::clamp(-z_trunk.dot(n), -1.0, 1.0));
  // d/dt (-z . n) with dz/dt = w x z
  out.rate = w_WTrunk.dot(n.cross(z_trunk));
  return out;
}

}  // namespace pushsim::control
