#include "control/model/kinematics.hpp"

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "control/model/checks.hpp"
#include "control/model/configuration.hpp"
#include "control/model/so3.hpp"

namespace pushsim::control {
namespace {

// position of a point relative to the reference point of the spatial quantities
Eigen::Vector3d relative(const Data& data, const Eigen::Vector3d& p_W) { return p_W - data.p_WRef; }

// velocity of the body-fixed point at r (relative to p_WRef) for the spatial twist V
Eigen::Vector3d pointVelocityAt(const Vector6d& V, const Eigen::Vector3d& r) {
  return V.head<3>() + V.tail<3>().cross(r);
}

// classical acceleration of the body-fixed point at r for twist V and spatial acceleration A
Eigen::Vector3d pointAccelerationAt(const Vector6d& V, const Vector6d& A, const Eigen::Vector3d& r) {
  return A.head<3>() + A.tail<3>().cross(r) + V.tail<3>().cross(pointVelocityAt(V, r));
}

// X_WB and the J_W column of body b from its parent's pose: the one body step of the tree's
// pass, shared by forwardKinematics and forwardKinematicsBodies so that both give the same bits
void updateBody(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int b) {
  const Body& body = model.bodies[b];
  const Eigen::Isometry3d& X_WP = data.X_WB[body.parent];
  // joint frame at zero angle
  Eigen::Matrix3d R_WJ;
  if (data.origin_rotated[b]) {
    R_WJ.noalias() = X_WP.linear() * body.X_PB.linear();
  } else {
    R_WJ = X_WP.linear();
  }
  Eigen::Isometry3d& X_WBody = data.X_WB[b];
  X_WBody.translation() = X_WP.translation() + X_WP.linear() * body.X_PB.translation();
  const double angle = q[body.idx_q];
  Eigen::Vector3d axis_W;
  const int i = data.axis_index[b];
  if (i >= 0) {
    // rotation about +-e_i mixes the two other columns of R_WJ
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    const double c = std::cos(angle);
    const double s = data.axis_sign[b] * std::sin(angle);
    auto R = X_WBody.linear();
    R.col(i) = R_WJ.col(i);
    R.col(j) = c * R_WJ.col(j) + s * R_WJ.col(k);
    R.col(k) = c * R_WJ.col(k) - s * R_WJ.col(j);
    axis_W = data.axis_sign[b] * R_WJ.col(i);
  } else {
    X_WBody.linear().noalias() = R_WJ * axisAngleRotation(body.axis_B, angle);
    axis_W = R_WJ * body.axis_B;
  }
  // a revolute joint: rotation about axis_W through the body origin
  auto col = data.J_W.col(body.idx_v);
  col.head<3>() = relative(data, X_WBody.translation()).cross(axis_W);
  col.tail<3>() = axis_W;
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::checkData("forwardKinematics", model, data);
  detail::checkSize("forwardKinematics", "q", q.size(), model.nq);

  // base: the reference point of this evaluation is the base origin, so the base dofs'
  // motion subspaces are pure translations and rotations along the base axes
  const Eigen::Matrix3d R_WB = baseQuaternion(q).normalized().toRotationMatrix();
  data.X_WB[0].linear() = R_WB;
  data.X_WB[0].translation() = q.head<3>();
  data.p_WRef = q.head<3>();
  data.J_W.leftCols<6>().setZero();
  data.J_W.block<3, 3>(0, 0) = R_WB;
  data.J_W.block<3, 3>(3, 3) = R_WB;

  for (int b = 1; b < data.nb; ++b) updateBody(model, data, q, b);
}

void forwardKinematicsBodies(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                             std::span<const int> bodies) {
  detail::checkData("forwardKinematicsBodies", model, data);
  detail::checkSize("forwardKinematicsBodies", "q", q.size(), model.nq);
  for (const int b : bodies) {
    if (b < 1 || b >= data.nb) throw std::invalid_argument("forwardKinematicsBodies: no body " + std::to_string(b));
    updateBody(model, data, q, b);
  }
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  forwardKinematics(model, data, q);
  detail::checkSize("forwardKinematics", "v", v.size(), model.nv);

  // the reference frame is inertial (fixed where the base is now), so a motion vector fixed
  // in a body changes as V x S, and accelerations propagate as A_child = A_parent + Sdot qd
  const Vector6d V0 = data.J_W.leftCols<6>() * v.head<6>();
  data.V_W.col(0) = V0;
  for (int k = 0; k < 6; ++k) data.dJ_W.col(k) = spatial::crossMotion(V0, data.J_W.col(k));
  // the base's own drift is V0 x V0 = 0
  data.A_W.col(0).setZero();
  for (int b = 1; b < data.nb; ++b) {
    const int parent = model.bodies[b].parent;
    const int k = model.bodies[b].idx_v;
    data.V_W.col(b) = data.V_W.col(parent) + data.J_W.col(k) * v[k];
    data.dJ_W.col(k) = spatial::crossMotion(data.V_W.col(b), data.J_W.col(k));
    data.A_W.col(b) = data.A_W.col(parent) + data.dJ_W.col(k) * v[k];
  }
}

void updateFramePlacements(const Model& model, Data& data) {
  detail::checkData("updateFramePlacements", model, data);
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& frame = model.frames[f];
    data.X_WF[f] = data.X_WB[frame.body] * frame.X_BF;
  }
}

Eigen::Isometry3d framePlacement(const Model& model, const Data& data, int frame) {
  detail::checkFrame("framePlacement", model, frame);
  const Frame& f = model.frames[frame];
  return data.X_WB[f.body] * f.X_BF;
}

void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  detail::checkFrame("frameJacobian", model, frame);
  detail::checkSize("frameJacobian", "J rows", J.rows(), 6);
  detail::checkSize("frameJacobian", "J cols", J.cols(), model.nv);
  const Frame& f = model.frames[frame];
  const Eigen::Isometry3d X_WF = data.X_WB[f.body] * f.X_BF;
  const Eigen::Vector3d r = relative(data, X_WF.translation());
  J.setZero();
  // only the dofs on the path to the root move the frame
  for (int k = data.body_last_dof[f.body]; k >= 0; k = data.dof_parent[k]) {
    const auto S = data.J_W.col(k);
    J.col(k).head<3>() = S.head<3>() + S.tail<3>().cross(r);
    J.col(k).tail<3>() = S.tail<3>();
  }
  if (rf == ReferenceFrame::Local) {
    const Eigen::Matrix3d R_FW = X_WF.linear().transpose();
    for (int k = data.body_last_dof[f.body]; k >= 0; k = data.dof_parent[k]) {
      J.col(k).head<3>() = R_FW * J.col(k).head<3>();
      J.col(k).tail<3>() = R_FW * J.col(k).tail<3>();
    }
  }
}

Vector6d frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  detail::checkFrame("frameVelocity", model, frame);
  const Frame& f = model.frames[frame];
  const Eigen::Isometry3d X_WF = data.X_WB[f.body] * f.X_BF;
  const Vector6d V = data.V_W.col(f.body);
  Vector6d out;
  out.head<3>() = pointVelocityAt(V, relative(data, X_WF.translation()));
  out.tail<3>() = V.tail<3>();
  if (rf == ReferenceFrame::Local) {
    out.head<3>() = X_WF.linear().transpose() * out.head<3>();
    out.tail<3>() = X_WF.linear().transpose() * out.tail<3>();
  }
  return out;
}

Vector6d frameJdotV(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  detail::checkFrame("frameJdotV", model, frame);
  const Frame& f = model.frames[frame];
  const Eigen::Isometry3d X_WF = data.X_WB[f.body] * f.X_BF;
  const Vector6d V = data.V_W.col(f.body);
  const Vector6d A = data.A_W.col(f.body);
  const Eigen::Vector3d r = relative(data, X_WF.translation());
  Vector6d out;
  out.tail<3>() = A.tail<3>();
  if (rf == ReferenceFrame::LocalWorldAligned) {
    out.head<3>() = pointAccelerationAt(V, A, r);
  } else {
    // d/dt (R^T v_p) = R^T (p'' - w x v_p): the w x v_p term of p'' cancels
    const Eigen::Matrix3d R_FW = X_WF.linear().transpose();
    out.head<3>() = R_FW * (A.head<3>() + A.tail<3>().cross(r));
    out.tail<3>() = R_FW * out.tail<3>();
  }
  return out;
}

void pointJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_B,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  detail::checkBody("pointJacobian", model, body);
  detail::checkSize("pointJacobian", "J rows", J.rows(), 3);
  detail::checkSize("pointJacobian", "J cols", J.cols(), model.nv);
  const Eigen::Vector3d r = relative(data, data.X_WB[body] * p_B);
  J.setZero();
  for (int k = data.body_last_dof[body]; k >= 0; k = data.dof_parent[k]) {
    const auto S = data.J_W.col(k);
    J.col(k) = S.head<3>() + S.tail<3>().cross(r);
  }
}

Eigen::Vector3d pointVelocity(const Model& model, const Data& data, int body,
                              const Eigen::Vector3d& p_B) {
  detail::checkBody("pointVelocity", model, body);
  return pointVelocityAt(data.V_W.col(body), relative(data, data.X_WB[body] * p_B));
}

Eigen::Vector3d pointJdotV(const Model& model, const Data& data, int body,
                           const Eigen::Vector3d& p_B) {
  detail::checkBody("pointJdotV", model, body);
  return pointAccelerationAt(data.V_W.col(body), data.A_W.col(body),
                             relative(data, data.X_WB[body] * p_B));
}

}  // namespace pushsim::control
