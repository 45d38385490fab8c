#pragma once
// State costs Q of the full-state LQR, on x = [dq; v] (2 nv; contact_linearization.hpp).
//
// Plain LQR (thesis sec. 3.5): diagonal weights on the base pose and the joint angles and on
// their rates. dq's base part is the base position error in base axes [m] and the rotation
// vector of the orientation error [rad] (difference() of configuration.hpp).
//
// LQR-momentum (thesis sec. 3.4, eqs. 3.21-3.31): the cost of task-space quantities that
// are linear in x, Q = T^T Q_task T (3.21-3.22). With the centroidal momentum matrix A_G of q0
// (6 x nv, rows (linear; angular), momentum.hpp) and A_G1 its linear rows:
//     CoM displacement  d p_Com = A_G1 dq / mass                                 (3.24-3.25)
//     Q1 = A_G1^T Q_com A_G1 / mass^2    on dq                                   (3.27-3.28)
//     Q2 = A_G^T  Q_G   A_G              on v  (h_G = A_G v)                     (3.29-3.30)
//     Q  = blkdiag(Q1, Q2) + Q_R                                                  (3.31)
// Either cost may add terms on the world pose and velocity of frames (a swing sole, thesis
// sec. 4.4), linear in x through the frame Jacobian J_F (LocalWorldAligned) of q0:
//     Q += blkdiag(J_F^T W_pose J_F, J_F^T W_rate J_F)
// Q_R is a small plain-LQR regularisation (joints, and optionally the base) that makes the
// posture modes the CoM and momentum do not see cost something.
// The units of the weights are 1 / (unit of the weighted quantity)^2; only their ratio to
// R (lqr_design.hpp) matters.
#include <Eigen/Core>
#include <string>

#include "control/model/data.hpp"
#include "control/model/model.hpp"
#include "control/model/spatial.hpp"

namespace pushsim::control {

/// Diagonal weights of the plain LQR cost.
struct PlainLqrWeights {
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();     // [1/m^2], base axes
  Eigen::Vector3d base_orientation = Eigen::Vector3d::Zero();  // [1/rad^2]
  Eigen::VectorXd joint_position;                              // nj [1/rad^2]
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();   // [1/(m/s)^2]
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();  // [1/(rad/s)^2]
  Eigen::VectorXd joint_velocity;                              // nj [1/(rad/s)^2]
};

/// Weights of the LQR-momentum cost.
struct MomentumLqrWeights {
  Eigen::Matrix3d Q_com = Eigen::Matrix3d::Zero();  // on the CoM displacement [1/m^2]
  Matrix6d Q_G = Matrix6d::Zero();  // on h_G: [1/(kg m/s)^2] linear, [1/(kg m^2/s)^2] angular
  PlainLqrWeights Q_R;              // regularisation (3.31)
};

/// Weights of a frame's pose and velocity in world axes: (linear; angular).
struct FrameLqrWeights {
  std::string frame;
  Vector6d pose = Vector6d::Zero();  // [1/m^2] x3, [1/rad^2] x3
  Vector6d rate = Vector6d::Zero();  // [1/(m/s)^2] x3, [1/(rad/s)^2] x3
};

/// The 2nv x 2nv diagonal plain-LQR cost.
/// @throws std::invalid_argument on wrong sizes or negative or non-finite weights.
Eigen::MatrixXd plainLqrCost(const Model& model, const PlainLqrWeights& w);

/// The 2nv x 2nv LQR-momentum cost at posture q0 (uses data's momentum buffers).
/// @throws std::invalid_argument on wrong sizes, Q_com or Q_G not symmetric positive
///   semidefinite, or bad regularisation weights.
Eigen::MatrixXd momentumLqrCost(const Model& model, Data& data, const Eigen::VectorXd& q0,
                                const MomentumLqrWeights& w);

/// Q += the frame's cost at posture q0 (uses data's kinematics buffers).
/// @throws std::invalid_argument on an unknown frame, wrong sizes, or negative or non-finite
///   weights.
void addFrameLqrCost(const Model& model, Data& data, const Eigen::VectorXd& q0,
                     const FrameLqrWeights& w, Eigen::MatrixXd& Q);

}  // namespace pushsim::control
