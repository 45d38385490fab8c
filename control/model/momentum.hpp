#pragma once
// Centre of mass and centroidal momentum (Orin & Goswami 2008).
// The centroidal momentum h_G = A_G(q) v is (l; k_G): the linear momentum l = mass * v_WCom
// [kg m/s] and the angular momentum about the CoM k_G [kg m^2/s], both in world axes, in the
// (linear; angular) order used everywhere in control/model. Its rate is
// dh_G/dt = A_G qdd + Adot v = (sum of external forces; their moment about the CoM).
// J_Com = A_G.topRows(3) / mass.
#include <Eigen/Core>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

/// data.mass and data.p_WCom for configuration q. @throws std::invalid_argument on sizes.
const Eigen::Vector3d& centerOfMass(const Model& model, Data& data,
                                    const Eigen::Ref<const Eigen::VectorXd>& q);

/// data.J_Com (3 x nv), data.A_G and data.p_WCom for configuration q.
const Eigen::Matrix3Xd& jacobianCenterOfMass(const Model& model, Data& data,
                                             const Eigen::Ref<const Eigen::VectorXd>& q);

/// data.A_G, data.J_Com, data.p_WCom for configuration q.
const Matrix6Xd& computeCentroidalMomentumMatrix(const Model& model, Data& data,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q);

/// Everything above plus data.h_G, data.v_WCom and data.dA_G_v (Adot v) at (q, v).
/// Runs computeAllTerms (M, h, g come for free).
void computeCentroidalDynamics(const Model& model, Data& data,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace pushsim::control
