#include "control/model/data.hpp"

#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

void require(const Model& model, bool ok, const std::string& what) {
  if (!ok) {
    throw std::invalid_argument("Data: model '" + model.name + "' (" + model.source +
                                ") is inconsistent: " + what);
  }
}

}  // namespace

Data::Data(const Model& model)
    : nq(model.nq), nv(model.nv), nj(model.nj), nb(static_cast<int>(model.bodies.size())) {
  require(model, nb >= 1 && nj == nb - 1 && nq == 7 + nj && nv == 6 + nj &&
              static_cast<int>(model.joint_names.size()) == nj,
          "sizes nq, nv, nj and the body count disagree");
  for (int b = 1; b < nb; ++b) {
    const int parent = model.bodies[b].parent;
    require(model, parent >= 0 && parent < b, "body '" + model.bodies[b].name +
                                           "' does not come after its parent (depth-first order)");
    require(model, model.bodies[b].idx_v == 5 + b && model.bodies[b].idx_q == 6 + b,
            "body '" + model.bodies[b].name + "' has unexpected idx_q/idx_v");
  }
  for (const Frame& frame : model.frames) {
    require(model, frame.body >= 0 && frame.body < nb, "frame '" + frame.name + "' has no body");
  }

  dof_parent.assign(nv, -1);
  dof_body.assign(nv, 0);
  dof_depth.assign(nv, 0);
  body_last_dof.assign(nb, 5);
  for (int k = 1; k < 6; ++k) dof_parent[k] = k - 1;
  for (int b = 1; b < nb; ++b) {
    const int k = 5 + b;
    dof_body[k] = b;
    dof_parent[k] = body_last_dof[model.bodies[b].parent];
    body_last_dof[b] = k;
  }
  for (int k = 0; k < nv; ++k) dof_depth[k] = dof_parent[k] < 0 ? 1 : dof_depth[dof_parent[k]] + 1;
  ancestor_begin.assign(nv + 1, 0);
  for (int k = 0; k < nv; ++k) {
    for (int i = dof_parent[k]; i >= 0; i = dof_parent[i]) ancestors.push_back(i);
    ancestor_begin[k + 1] = static_cast<int>(ancestors.size());
  }

  axis_index.assign(nb, -1);
  axis_sign.assign(nb, 1.0);
  origin_rotated.assign(nb, 0);
  for (int b = 1; b < nb; ++b) {
    const Body& body = model.bodies[b];
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
      if (body.axis_B == e || body.axis_B == -e) {
        axis_index[b] = i;
        axis_sign[b] = body.axis_B[i];
      }
    }
    origin_rotated[b] = body.X_PB.linear() == Eigen::Matrix3d::Identity() ? 0 : 1;
  }

  X_WB.assign(nb, Eigen::Isometry3d::Identity());
  X_WF.assign(model.frames.size(), Eigen::Isometry3d::Identity());
  J_W = Matrix6Xd::Zero(6, nv);
  V_W = Matrix6Xd::Zero(6, nb);
  dJ_W = Matrix6Xd::Zero(6, nv);
  A_W = Matrix6Xd::Zero(6, nb);
  I_W.assign(nb, spatial::Inertia{});
  Ic_W.assign(nb, spatial::Inertia{});
  F_W = Matrix6Xd::Zero(6, nv);
  f_W = Matrix6Xd::Zero(6, nb);
  M = Eigen::MatrixXd::Zero(nv, nv);
  h = Eigen::VectorXd::Zero(nv);
  g = Eigen::VectorXd::Zero(nv);
  tau = Eigen::VectorXd::Zero(nv);
  C = Eigen::MatrixXd::Zero(nv, nv);
  qdd = Eigen::VectorXd::Zero(nv);
  gen_force = Eigen::VectorXd::Zero(nv);
  B_W.assign(nb, Matrix6d::Zero());
  L_values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ancestors.size()));
  D = Eigen::VectorXd::Zero(nv);
  Dinv = Eigen::VectorXd::Zero(nv);
  mass = model.total_mass;
  J_Com = Eigen::Matrix3Xd::Zero(3, nv);
  A_G = Matrix6Xd::Zero(6, nv);
}

}  // namespace pushsim::control
