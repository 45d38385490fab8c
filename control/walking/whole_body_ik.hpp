#pragma once
// Whole-body reference of the walking stack (thesis Fig. 4.4, "IK + feed forward"): the
// configuration q_ref, velocity v_ref and acceleration a_ref that put both soles, the CoM and
// the base orientation where the walking layers want them, with every joint off the legs held
// at its posture angle.
//
// Unknowns: the base (6) and the leg joints (the joints on the paths from the base to the
// soles, 7 per leg here); the held joints are set, not solved. Task rows (18 for two soles):
//     r = [ p_WS - p_WS*,  log(R_WS R_WS*^T)     6 per sole, world axes          [m, rad]
//           p_WCom - p_WCom*                      3                              [m]
//           log(R_WB*^T R_WB)                     3, base axes                   [rad] ]
// With more unknowns than rows (hip and ankle rotation both turn a leg about its length),
// each Gauss-Newton step is the step closest to the one that returns the legs to their
// posture angles, among those that solve the linearized tasks:
//     dv = z + J^T (J J^T)^-1 (-r - J z),    z = -(posture error),
// so the tasks are met exactly and the redundancy cannot drift along a gait. Velocity and
// acceleration come from the same rows at the solution (min-norm, the held joints at rest;
// so v is dq/dt on every task row, and differs from it only by the slow motion along the
// redundancy that the posture pull makes, a fraction of a percent along a gait):
//     J v = [v_WS*; w_WS*; v_WCom*; R_WB^T w_WB*]
//     J a = [a_WS*; dw_WS*; a_WCom*; R_WB^T dw_WB*] - Jdot v
// with Jdot v of each sole from frameJdotV and of the CoM as sum_b m_b (drift acceleration
// of body b's CoM) / mass.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "control/model/data.hpp"
#include "control/model/model.hpp"
#include "control/model/spatial.hpp"

namespace pushsim::control {

/// Where the walking layers want the robot at one instant.
struct WholeBodyTargets {
  Eigen::Isometry3d X_WSole[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Vector6d V_WSole[2] = {Vector6d::Zero(), Vector6d::Zero()};  // (v; w), world axes [m/s; rad/s]
  Vector6d A_WSole[2] = {Vector6d::Zero(), Vector6d::Zero()};  // (a; dw) [m/s^2; rad/s^2]
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d a_WCom = Eigen::Vector3d::Zero();  // [m/s^2]
  Eigen::Quaterniond quat_WBase = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_WBase = Eigen::Vector3d::Zero();   // world axes [rad/s]
  Eigen::Vector3d dw_WBase = Eigen::Vector3d::Zero();  // [rad/s^2]
};

struct WholeBodyIkDef {
  int max_iterations = 10;     // Gauss-Newton steps per solve (warm-started: 1-2 suffice)
  double tolerance = 1e-10;    // task residual norm that ends the iteration [m, rad]
};

/// The immutable part: which frames are the soles, which joints are solved.
struct WholeBodyIkModel {
  int sole_frame[2] = {-1, -1};  // left, right
  std::vector<int> solved_dofs;  // columns of v that are unknowns: the base, then the leg joints
  std::vector<int> held_joints;  // joints (0..nj-1) held at the posture
  int rows = 18;
};

/// @throws std::invalid_argument naming a sole frame that the model does not have, or if the
///   two soles share their leg.
WholeBodyIkModel makeWholeBodyIkModel(const Model& model, const std::string& left_sole,
                                      const std::string& right_sole);

/// Scratch for one model; built once, then the solve never allocates.
struct WholeBodyIkData {
  WholeBodyIkData(const Model& model, const WholeBodyIkModel& ik);
  Data data;
  Eigen::MatrixXd J_frame;   // 6 x nv
  Eigen::MatrixXd J;         // rows x unknowns
  Eigen::MatrixXd JJt;       // rows x rows
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd r, rhs, y; // rows
  Eigen::VectorXd z, dx;     // unknowns
  Eigen::VectorXd dv;        // nv
};

struct WholeBodyIkResult {
  bool converged = false;
  double residual = 0.0;  // task residual norm at q [m, rad]
  int iterations = 0;
};

/// Solves for q (in: the warm start, e.g. last tick's q_ref; out: the reference), and writes
/// v and a (size nv). q_posture gives the held joints' angles and the legs' preferred angles.
/// No allocation. @pre sizes nq / nv (assertions).
WholeBodyIkResult solveWholeBodyIk(const Model& model, const WholeBodyIkModel& ik,
                                   const WholeBodyIkDef& def, WholeBodyIkData& ws,
                                   const WholeBodyTargets& targets,
                                   const Eigen::VectorXd& q_posture, Eigen::VectorXd& q,
                                   Eigen::VectorXd& v, Eigen::VectorXd& a);

/// The task residual r (18) at q: what solveWholeBodyIk drives to zero. Allocates (tests,
/// reports).
Eigen::VectorXd wholeBodyIkResidual(const Model& model, const WholeBodyIkModel& ik,
                                    const WholeBodyTargets& targets, const Eigen::VectorXd& q);

/// The task Jacobian (18 x nv, every column of v) at q: the rates J v that the velocity rows
/// set. Allocates (tests, reports).
Eigen::MatrixXd wholeBodyIkTaskJacobian(const Model& model, const WholeBodyIkModel& ik,
                                        const Eigen::VectorXd& q);

}  // namespace pushsim::control
