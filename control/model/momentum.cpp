#include "control/model/momentum.hpp"

#include "control/model/algorithm_steps.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"

namespace pushsim::control {
namespace detail {

void centroidalMatrix(const Model& /*model*/, Data& data) {
  const spatial::Inertia& whole = data.Ic_W[0];
  data.mass = whole.m;
  const Eigen::Vector3d c = whole.h / whole.m;  // CoM relative to p_WRef
  data.p_WCom = data.p_WRef + c;
  // column k is the momentum of the subtree moved by dof k, F_W.col(k) = Ic S_k about
  // p_WRef, with its moment shifted to the CoM
  for (int k = 0; k < data.nv; ++k) {
    const auto F = data.F_W.col(k);
    data.A_G.col(k).head<3>() = F.head<3>();
    data.A_G.col(k).tail<3>() = F.tail<3>() - c.cross(F.head<3>());
  }
  data.J_Com = data.A_G.topRows<3>() / whole.m;
}

}  // namespace detail

const Eigen::Vector3d& centerOfMass(const Model& model, Data& data,
                                    const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (int b = 0; b < data.nb; ++b) {
    const SpatialInertia& in = model.bodies[b].inertia;
    mass += in.mass;
    first_moment += in.mass * (data.X_WB[b] * in.p_BCom);
  }
  data.mass = mass;
  data.p_WCom = first_moment / mass;
  return data.p_WCom;
}

const Matrix6Xd& computeCentroidalMomentumMatrix(const Model& model, Data& data,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q) {
  crba(model, data, q);
  detail::centroidalMatrix(model, data);
  return data.A_G;
}

const Eigen::Matrix3Xd& jacobianCenterOfMass(const Model& model, Data& data,
                                             const Eigen::Ref<const Eigen::VectorXd>& q) {
  computeCentroidalMomentumMatrix(model, data, q);
  return data.J_Com;
}

void computeCentroidalDynamics(const Model& model, Data& data,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& v) {
  computeAllTerms(model, data, q, v);
}

}  // namespace pushsim::control
