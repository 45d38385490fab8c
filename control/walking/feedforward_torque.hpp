#pragma once
// Feed-forward torque of a whole-body reference (thesis sec. 4.4): inverse dynamics of
// (q_ref, v_ref, a_ref) with the contact wrenches of the supporting soles,
//     M a + h = S^T tau + sum_i J_i^T f_i                                        (3.1)
// The 6 base rows do not contain tau, so they fix the net contact wrench:
//     sum_i J_i,base^T f_i = (M a + h)_base        and then     tau = (M a + h)_joints - sum_i J_i,joints^T f_i.
// On one sole f is that 6x6 solve. In double support the split between the soles is free
// (internal forces), and the thesis found its choice crucial for the ZMP to follow the plan:
// the net ZMP is fixed by the motion, but only a split whose soles each keep their CoP inside
// their rectangle can be realised. A small QP chooses it:
//     minimize   sum_i  w_t |f_i,tangential|^2 + w_n f_i,n^2 + |n_i,c|^2 / L^2
//     subject to the base rows,  f_i,n >= min_force,  CoP_i inside the sole shrunk by margin,
//                |f_i,t| <= mu f_i,n (pyramid)
// where n_i,c is the moment about the sole's centre point c_i. Moments cost, normal forces
// (almost) do not, so the weight goes to the sole under the ZMP, each CoP as close to its
// centre as the net wrench allows: with the ZMP reference on one sole the other is unloaded,
// ready to lift. Wrenches are (f; n) at the sole origin, world axes (contact.hpp).
#include <Eigen/Core>

#include "control/model/data.hpp"
#include "control/model/model.hpp"
#include "control/model/spatial.hpp"
#include "control/qp/qp_problem.hpp"
#include "control/qp/qp_solver.hpp"
#include "control/walking/sole_pose.hpp"
#include "control/walking/sole_wrench.hpp"

namespace pushsim::control {

// ContactForceDistributionDef (the cost and the rows) lives in sole_wrench.hpp, shared with the
// whole-body inverse-dynamics QP (control/wbc/id_qp.hpp).

struct FeedforwardModel {
  int sole_frame[2] = {-1, -1};            // left, right
  SoleRectangle sole[2];                   // each sole's contact patch [m]
  Eigen::Vector2d p_SCentre[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // [m]
};

/// Scratch, built once; computeFeedforwardTorque never allocates.
struct FeedforwardData {
  explicit FeedforwardData(const Model& model);
  Data data;
  Eigen::MatrixXd J[2];           // 6 x nv sole Jacobians
  QpProblem qp;                   // 12 wrench entries, 6 base rows, 18 inequality rows
  QpWorkspace qp_ws;
  QpResult qp_result;
  Vector6d f[2];                  // the wrenches found [N, N m]
  Eigen::Vector2d p_WZmp = Eigen::Vector2d::Zero();  // ZMP of those wrenches [m]
};

enum class FeedforwardStatus {
  Ok,
  LeastSquares,  // double support: no split satisfies the sole rows; the minimum-norm split
                 // of the base rows was used
  Singular,      // the base rows cannot be solved (a degenerate sole Jacobian)
};

const char* toString(FeedforwardStatus status);

/// tau (nj) = the feed-forward torque of (q, v, a) on the soles in `support` (left, right;
/// at least one). Also fills ws.f and ws.p_WZmp.
FeedforwardStatus computeFeedforwardTorque(const Model& model, const FeedforwardModel& ff,
                                           const ContactForceDistributionDef& def,
                                           FeedforwardData& ws, const bool support[2],
                                           const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                           const Eigen::VectorXd& a, Eigen::VectorXd& tau);

}  // namespace pushsim::control
