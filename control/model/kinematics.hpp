#pragma once
// Forward kinematics, frame and point Jacobians, and their drift terms Jdot * v.
//
// Axes of frame quantities (ReferenceFrame):
// - LocalWorldAligned: at the frame origin, world axes. A frame Jacobian J maps v to
//   (v_WF; w_WF): the linear velocity of the frame origin and the angular velocity, both in W.
//   Jdot v is then the classical acceleration (p_WF''; w_WF') at qdd = 0.
// - Local: at the frame origin, frame axes: J maps v to R_WF^T (v_WF; w_WF), and Jdot v is
//   d/dt of that at qdd = 0 (the spatial acceleration in frame axes).
// Jacobian rows are (linear; angular); columns follow v (model.hpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

enum class ReferenceFrame { LocalWorldAligned, Local };

/// Body poses data.X_WB and motion subspaces data.J_W for configuration q.
/// @throws std::invalid_argument on wrong sizes or a Data built for another model.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Only the listed bodies' X_WB and J_W columns, in the order given, each from its parent's
/// pose in data: the same numbers forwardKinematics gives them, for a caller that changes the
/// joints of a chain (an arm's IK and its collision poses) and keeps the rest of the tree.
/// @pre every listed body's parent is listed before it or already posed in data for q (the
///   joints inwards of the chain are those data was posed with).
/// @throws std::invalid_argument on wrong sizes or a body index out of range.
void forwardKinematicsBodies(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                             std::span<const int> bodies);

/// As above, plus body velocities data.V_W, data.dJ_W and the drift accelerations data.A_W.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);

/// data.X_WF for every frame of the model. @pre forwardKinematics(q).
void updateFramePlacements(const Model& model, Data& data);

/// Pose X_WF of one frame. @pre forwardKinematics(q). @throws std::out_of_range.
Eigen::Isometry3d framePlacement(const Model& model, const Data& data, int frame);

/// 6 x nv Jacobian of a frame, written into J (which must be 6 x nv; columns of dofs that do
/// not move the frame are zero). @pre forwardKinematics(q).
/// @throws std::invalid_argument on a wrong size, std::out_of_range on a bad frame index.
void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                   Eigen::Ref<Eigen::MatrixXd> J);

/// Velocity (linear; angular) of a frame [m/s; rad/s]. @pre forwardKinematics(q, v).
Vector6d frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame rf);

/// Jdot v of the frame Jacobian (see the top of this file) [m/s^2; rad/s^2].
/// @pre forwardKinematics(q, v).
Vector6d frameJdotV(const Model& model, const Data& data, int frame, ReferenceFrame rf);

/// 3 x nv Jacobian of the world velocity of the point p_B fixed on body `body` (body-frame
/// coordinates [m]), world axes. J must be 3 x nv. @pre forwardKinematics(q).
void pointJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_B,
                   Eigen::Ref<Eigen::MatrixXd> J);

/// World velocity of that point [m/s]. @pre forwardKinematics(q, v).
Eigen::Vector3d pointVelocity(const Model& model, const Data& data, int body,
                              const Eigen::Vector3d& p_B);

/// Its classical acceleration at qdd = 0 (pointJacobian's Jdot v) [m/s^2].
/// @pre forwardKinematics(q, v).
Eigen::Vector3d pointJdotV(const Model& model, const Data& data, int body,
                           const Eigen::Vector3d& p_B);

}  // namespace pushsim::control
