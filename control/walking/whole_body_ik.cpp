#include "control/walking/whole_body_ik.hpp"

#include <cassert>
#include <stdexcept>

#include "control/model/configuration.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/so3.hpp"

namespace pushsim::control {
namespace {

// the task residual and its Jacobian over the solved dofs at q (kinematics of q in ws.data)
void evaluateTasks(const Model& model, const WholeBodyIkModel& ik, const WholeBodyTargets& t,
                   const Eigen::VectorXd& q, WholeBodyIkData& ws) {
  Data& d = ws.data;
  jacobianCenterOfMass(model, d, q);  // runs forwardKinematics(q)
  const int n = static_cast<int>(ik.solved_dofs.size());
  for (int s = 0; s < 2; ++s) {
    const int frame = ik.sole_frame[s];
    const Eigen::Isometry3d X = framePlacement(model, d, frame);
    frameJacobian(model, d, frame, ReferenceFrame::LocalWorldAligned, ws.J_frame);
    for (int c = 0; c < n; ++c) ws.J.block<6, 1>(6 * s, c) = ws.J_frame.col(ik.solved_dofs[c]);
    ws.r.segment<3>(6 * s) = X.translation() - t.X_WSole[s].translation();
    ws.r.segment<3>(6 * s + 3) = logSO3(X.linear() * t.X_WSole[s].linear().transpose());
  }
  for (int c = 0; c < n; ++c) ws.J.block<3, 1>(12, c) = d.J_Com.col(ik.solved_dofs[c]);
  ws.r.segment<3>(12) = d.p_WCom - t.p_WCom;
  ws.J.block(15, 0, 3, n).setZero();
  ws.J.block<3, 3>(15, 3).setIdentity();  // the base's angular velocity is in base axes
  ws.r.segment<3>(15) = quatLog(t.quat_WBase.conjugate() * baseQuaternion(q));
}

// x = J^T (J J^T)^-1 b for the factorized J J^T
void minimumNorm(WholeBodyIkData& ws, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  ws.y = ws.llt.solve(b);
  x.noalias() = ws.J.transpose() * ws.y;
}

void scatter(const WholeBodyIkModel& ik, const Eigen::VectorXd& x, Eigen::VectorXd& v) {
  v.setZero();
  for (size_t c = 0; c < ik.solved_dofs.size(); ++c) v[ik.solved_dofs[c]] = x[static_cast<Eigen::Index>(c)];
}

}  // namespace

WholeBodyIkModel makeWholeBodyIkModel(const Model& model, const std::string& left_sole,
                                      const std::string& right_sole) {
  WholeBodyIkModel ik;
  const std::string names[2] = {left_sole, right_sole};
  std::vector<bool> leg(static_cast<size_t>(model.nj), false);
  for (int s = 0; s < 2; ++s) {
    ik.sole_frame[s] = model.findFrame(names[s]);
    if (ik.sole_frame[s] < 0) {
      throw std::invalid_argument("whole-body IK: the robot has no sole frame '" + names[s] + "'");
    }
    for (const int j : model.chainJoints(ik.sole_frame[s])) {
      if (leg[static_cast<size_t>(j)]) {
        throw std::invalid_argument("whole-body IK: the soles '" + left_sole + "' and '" + right_sole +
                                    "' share the joint '" + model.joint_names[static_cast<size_t>(j)] + "'");
      }
      leg[static_cast<size_t>(j)] = true;
    }
  }
  for (int k = 0; k < 6; ++k) ik.solved_dofs.push_back(k);
  for (int j = 0; j < model.nj; ++j) {
    if (leg[static_cast<size_t>(j)]) {
      ik.solved_dofs.push_back(6 + j);
    } else {
      ik.held_joints.push_back(j);
    }
  }
  return ik;
}

WholeBodyIkData::WholeBodyIkData(const Model& model, const WholeBodyIkModel& ik)
    : data(model),
      J_frame(6, model.nv),
      J(Eigen::MatrixXd::Zero(ik.rows, static_cast<Eigen::Index>(ik.solved_dofs.size()))),
      JJt(ik.rows, ik.rows),
      llt(ik.rows),
      r(ik.rows),
      rhs(ik.rows),
      y(ik.rows),
      z(static_cast<Eigen::Index>(ik.solved_dofs.size())),
      dx(static_cast<Eigen::Index>(ik.solved_dofs.size())),
      dv(model.nv) {}

WholeBodyIkResult solveWholeBodyIk(const Model& model, const WholeBodyIkModel& ik,
                                   const WholeBodyIkDef& def, WholeBodyIkData& ws,
                                   const WholeBodyTargets& t, const Eigen::VectorXd& q_posture,
                                   Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a) {
  assert(q.size() == model.nq && q_posture.size() == model.nq);
  assert(v.size() == model.nv && a.size() == model.nv);
  for (const int j : ik.held_joints) q[7 + j] = q_posture[7 + j];
  const int n = static_cast<int>(ik.solved_dofs.size());

  WholeBodyIkResult out;
  for (out.iterations = 0;; ++out.iterations) {
    evaluateTasks(model, ik, t, q, ws);
    out.residual = ws.r.norm();
    out.converged = out.residual <= def.tolerance;
    ws.JJt.noalias() = ws.J * ws.J.transpose();
    ws.llt.compute(ws.JJt);
    if (ws.llt.info() != Eigen::Success) {
      out.converged = false;
      break;
    }
    if (out.converged || out.iterations >= def.max_iterations) break;
    // the step nearest to the legs' return to their posture angles
    ws.z.head<6>().setZero();
    for (int c = 6; c < n; ++c) {
      const int dof = ik.solved_dofs[static_cast<size_t>(c)];
      ws.z[c] = q_posture[dof + 1] - q[dof + 1];  // joint j: v index 6 + j, q index 7 + j
    }
    ws.rhs.noalias() = -ws.r - ws.J * ws.z;
    minimumNorm(ws, ws.rhs, ws.dx);
    ws.dx += ws.z;
    scatter(ik, ws.dx, ws.dv);
    integrate(model, q, ws.dv, 1.0, q);
  }

  // velocity: the task rates at the solution, held joints at rest
  const Eigen::Matrix3d R_WB = baseQuaternion(q).toRotationMatrix();
  for (int s = 0; s < 2; ++s) ws.rhs.segment<6>(6 * s) = t.V_WSole[s];
  ws.rhs.segment<3>(12) = t.v_WCom;
  ws.rhs.segment<3>(15) = R_WB.transpose() * t.w_WBase;
  minimumNorm(ws, ws.rhs, ws.dx);
  scatter(ik, ws.dx, v);

  // acceleration: the task accelerations less the drift Jdot v at (q, v)
  Data& d = ws.data;
  forwardKinematics(model, d, q, v);
  for (int s = 0; s < 2; ++s) {
    ws.rhs.segment<6>(6 * s) =
        t.A_WSole[s] - frameJdotV(model, d, ik.sole_frame[s], ReferenceFrame::LocalWorldAligned);
  }
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) {
    const SpatialInertia& I = model.bodies[static_cast<size_t>(b)].inertia;
    if (I.mass > 0.0) drift += I.mass * pointJdotV(model, d, b, I.p_BCom);
  }
  ws.rhs.segment<3>(12) = t.a_WCom - drift / model.total_mass;
  ws.rhs.segment<3>(15) = R_WB.transpose() * t.dw_WBase;
  minimumNorm(ws, ws.rhs, ws.dx);
  scatter(ik, ws.dx, a);
  return out;
}

Eigen::VectorXd wholeBodyIkResidual(const Model& model, const WholeBodyIkModel& ik,
                                    const WholeBodyTargets& targets, const Eigen::VectorXd& q) {
  WholeBodyIkData ws(model, ik);
  evaluateTasks(model, ik, targets, q, ws);
  return ws.r;
}

Eigen::MatrixXd wholeBodyIkTaskJacobian(const Model& model, const WholeBodyIkModel& ik,
                                        const Eigen::VectorXd& q) {
  WholeBodyIkData ws(model, ik);
  const WholeBodyTargets none;
  evaluateTasks(model, ik, none, q, ws);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(ik.rows, model.nv);
  for (size_t c = 0; c < ik.solved_dofs.size(); ++c) J.col(ik.solved_dofs[c]) = ws.J.col(static_cast<Eigen::Index>(c));
  // the held joints move the CoM
  for (const int j : ik.held_joints) J.block<3, 1>(12, 6 + j) = ws.data.J_Com.col(6 + j);
  return J;
}

}  // namespace pushsim::control
