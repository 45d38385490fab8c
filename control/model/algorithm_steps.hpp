#pragma once
// Internal steps shared by the public algorithms (dynamics, momentum, contact). Each assumes
// the steps before it ran on the same Data; the public functions call them in order.
#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control::detail {

/// data.I_W from data.X_WB. @pre forwardKinematics(q).
void bodyInertias(const Model& model, Data& data);

/// data.Ic_W: composite inertia of every subtree. @pre bodyInertias.
void compositeInertias(const Model& model, Data& data);

/// data.M and data.F_W from the composite inertias (CRBA). @pre compositeInertias.
void massMatrix(const Model& model, Data& data);

/// data.f_W: subtree wrenches of the recursive Newton-Euler pass whose body accelerations
/// are already in data.f_W (overwritten). @pre bodyInertias, forwardKinematics(q, v).
void accelerationsToSubtreeWrenches(const Model& model, Data& data);

/// out[k] = J_W.col(k) . f_W.col(dof_body[k]) (generalized forces of the subtree wrenches).
void projectSubtreeWrenches(const Data& data, Eigen::Ref<Eigen::VectorXd> out);

/// The gravity spatial acceleration (-g_W; 0) of the "accelerate the base upwards" trick.
Vector6d gravityAcceleration(const Model& model);

/// forwardKinematics(q, v), bodyInertias, compositeInertias, massMatrix, and data.h.
void massAndBias(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v);

/// data.p_WCom, data.A_G, data.J_Com from the composites and data.F_W. @pre massMatrix.
void centroidalMatrix(const Model& model, Data& data);

}  // namespace pushsim::control::detail
