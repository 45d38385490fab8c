#pragma once
// Data: every scratch buffer and result of the control/model algorithms for one Model.
// Built once (this is the only place that allocates); afterwards no algorithm allocates.
// Fields are filled by the functions named beside them; reading a field before its
// function ran gives the values of the previous call (or zeros).
//
// Reference point: the spatial quantities (J_W, dJ_W, V_W, A_W, I_W, Ic_W, F_W, f_W)
// are in world axes about p_WRef, the base origin at the last forwardKinematics. Keeping the
// reference on the robot (not at the world origin) keeps the digits when it walks far away.
// Everything meant for users (poses, M, h, g, momenta, Jacobians) does not depend on it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "control/model/model.hpp"
#include "control/model/spatial.hpp"

namespace pushsim::control {

struct Data {
  /// Allocates every buffer for `model`.
  /// @throws std::invalid_argument if the model is inconsistent (sizes, parent order).
  explicit Data(const Model& model);

  int nq = 0;
  int nv = 0;
  int nj = 0;
  int nb = 0;  // bodies

  // --- topology, derived once from the model -------------------------------------------
  // dof_parent[k]: the nearest dof that moves dof k's column; -1 for v[0]. The base
  // dofs form the chain 0 <- 1 <- ... <- 5 and each joint dof hangs below its parent body's
  // last dof. Sorted: dof_parent[k] < k (the Model is depth-first).
  std::vector<int> dof_parent;
  std::vector<int> dof_body;       // body moved by dof k
  std::vector<int> body_last_dof;  // last (deepest) dof of body b: 5 for the base
  std::vector<int> dof_depth;      // number of dofs from k up to the root, k included
  // strict ancestors of dof k, nearest first: ancestors[ancestor_begin[k], ancestor_begin[k+1]).
  // For i = the p-th ancestor of k, i's own ancestors are k's list from p + 1 on: a chain.
  std::vector<int> ancestors;
  std::vector<int> ancestor_begin;
  // joint shortcuts for forward kinematics: most URDF joints turn about a coordinate axis of
  // an unrotated joint frame, which needs 12 multiplications instead of two 3x3 products
  std::vector<int> axis_index;        // i if axis_B = +-e_i exactly, else -1 (per body)
  std::vector<double> axis_sign;      // the sign of that e_i
  std::vector<char> origin_rotated;   // X_PB.linear() is not exactly the identity

  // --- forwardKinematics(q) ------------------------------------------------------------
  std::vector<Eigen::Isometry3d> X_WB;  // pose of each body in W
  Eigen::Vector3d p_WRef = Eigen::Vector3d::Zero();  // reference point (see above) [m]
  Matrix6Xd J_W;  // 6 x nv: spatial velocity of dof k's body per unit v[k] (motion subspace)
  // --- updateFramePlacements ------------------------------------------------------------
  std::vector<Eigen::Isometry3d> X_WF;  // pose of each Model::frames entry in W
  // --- forwardKinematics(q, v) ---------------------------------------------------------
  Matrix6Xd V_W;   // 6 x nb body spatial velocities [m/s; rad/s]
  Matrix6Xd dJ_W;  // 6 x nv time derivative of J_W's columns
  Matrix6Xd A_W;   // 6 x nb drift spatial accelerations: at qdd = 0, without gravity

  // --- dynamics ---------------------------------------------------------------------------
  std::vector<spatial::Inertia> I_W;   // body spatial inertias
  std::vector<spatial::Inertia> Ic_W;  // composite inertias of each subtree (crba)
  Matrix6Xd F_W;                       // 6 x nv: Ic_W[dof_body[k]] * J_W.col(k) (crba)
  Matrix6Xd f_W;                       // 6 x nb subtree wrenches (rnea scratch)
  Eigen::MatrixXd M;    // nv x nv joint-space inertia matrix, both triangles (crba)
  Eigen::VectorXd h;    // nv bias forces C v + g (nonLinearEffects, computeAllTerms)
  Eigen::VectorXd g;    // nv generalized gravity (computeGeneralizedGravity, computeAllTerms)
  Eigen::VectorXd tau;  // nv generalized forces of rnea: base wrench (B axes), joint torques
  Eigen::MatrixXd C;    // nv x nv Coriolis matrix with Mdot - 2C skew (computeCoriolisMatrix)
  Eigen::VectorXd qdd;  // nv accelerations of forwardDynamics [m/s^2, rad/s^2]
  Eigen::VectorXd gen_force;  // nv scratch: S^T tau - h
  std::vector<Matrix6d> B_W;  // composite Coriolis inertias (computeCoriolisMatrix)

  // --- mass matrix factorization M = L^T D L (factorizeMassMatrix) ----------------------
  // L is unit lower triangular with non-zeros only at (k, ancestor of k); L_values holds row
  // k's in the order of `ancestors`: L(k, ancestors[ancestor_begin[k] + p]) = L_values[that].
  Eigen::VectorXd L_values;
  Eigen::VectorXd D;     // diagonal of D
  Eigen::VectorXd Dinv;  // its inverse

  // --- numeric health ----------------------------------------------------------------------
  int numeric_warnings = 0;  // count of failed factorizations (M or a contact matrix not
                             // positive definite); the caller decides when to stop

  // --- momentum (computeAllTerms, centerOfMass, centroidalMomentum*) --------------------
  double mass = 0.0;                                  // [kg]
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();   // centre of mass in W [m]
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();   // its velocity [m/s]
  Eigen::Matrix3Xd J_Com;  // 3 x nv CoM Jacobian: v_WCom = J_Com v
  Matrix6Xd A_G;           // 6 x nv centroidal momentum matrix, rows (linear; angular at CoM)
  Vector6d h_G = Vector6d::Zero();       // centroidal momentum A_G v [kg m/s; kg m^2/s]
  Vector6d dA_G_v = Vector6d::Zero();    // Adot v, the drift of dh_G/dt [N; N m]
};

}  // namespace pushsim::control
