#include "control/model/dynamics.hpp"

#include "control/model/algorithm_steps.hpp"
#include "control/model/checks.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/mass_factorization.hpp"

namespace pushsim::control {
namespace detail {

Vector6d gravityAcceleration(const Model& model) {
  Vector6d a;
  a.head<3>() = -model.gravity_W;
  a.tail<3>().setZero();
  return a;
}

void bodyInertias(const Model& model, Data& data) {
  for (int b = 0; b < data.nb; ++b) {
    const SpatialInertia& in = model.bodies[b].inertia;
    const Eigen::Matrix3d& R = data.X_WB[b].linear();
    const Eigen::Vector3d c = R * in.p_BCom + (data.X_WB[b].translation() - data.p_WRef);
    spatial::Inertia& out = data.I_W[b];
    out.m = in.mass;
    out.h = in.mass * c;
    // parallel-axis theorem about the reference point
    out.I.noalias() = R * in.I_Com * R.transpose();
    out.I += in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
}

void compositeInertias(const Model& model, Data& data) {
  for (int b = 0; b < data.nb; ++b) data.Ic_W[b] = data.I_W[b];
  for (int b = data.nb - 1; b > 0; --b) data.Ic_W[model.bodies[b].parent] += data.Ic_W[b];
}

void massMatrix(const Model& /*model*/, Data& data) {
  // M(j, k) = S_j . (Ic_k S_k) for j on the path from k to the root: in world-frame
  // quantities no force needs transforming on the way up
  for (int k = data.nv - 1; k >= 0; --k) {
    const Vector6d F = data.Ic_W[data.dof_body[k]] * data.J_W.col(k);
    data.F_W.col(k) = F;
    data.M(k, k) = data.J_W.col(k).dot(F);
    for (int s = data.ancestor_begin[k]; s < data.ancestor_begin[k + 1]; ++s) {
      const int j = data.ancestors[s];
      const double m = data.J_W.col(j).dot(F);
      data.M(j, k) = m;
      data.M(k, j) = m;
    }
  }
}

void accelerationsToSubtreeWrenches(const Model& model, Data& data) {
  // Newton-Euler wrench of each body (rate of change of its momentum), then sums to the root
  for (int b = 0; b < data.nb; ++b) {
    const spatial::Inertia& I = data.I_W[b];
    const Vector6d V = data.V_W.col(b);
    const Vector6d A = data.f_W.col(b);
    data.f_W.col(b) = I * A + spatial::crossForce(V, I * V);
  }
  for (int b = data.nb - 1; b > 0; --b) data.f_W.col(model.bodies[b].parent) += data.f_W.col(b);
}

void projectSubtreeWrenches(const Data& data, Eigen::Ref<Eigen::VectorXd> out) {
  for (int k = 0; k < data.nv; ++k) out[k] = data.J_W.col(k).dot(data.f_W.col(data.dof_body[k]));
}

void massAndBias(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v) {
  // one kinematics pass, gravity folded into the accelerations of the bias pass
  forwardKinematics(model, data, q, v);
  bodyInertias(model, data);
  compositeInertias(model, data);
  massMatrix(model, data);
  const Vector6d ag = gravityAcceleration(model);
  for (int b = 0; b < data.nb; ++b) data.f_W.col(b) = data.A_W.col(b) + ag;
  accelerationsToSubtreeWrenches(model, data);
  projectSubtreeWrenches(data, data.h);
}

}  // namespace detail

namespace {

// motion -> force cross product as a matrix: (V x*) f = crossForce(V, f)
Matrix6d crossForceMatrix(const Vector6d& V) {
  const Eigen::Vector3d v = V.head<3>();
  const Eigen::Vector3d w = V.tail<3>();
  Matrix6d X = Matrix6d::Zero();
  const Eigen::Matrix3d W = (Eigen::Matrix3d() << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(),
                             w.x(), 0.0).finished();
  X.topLeftCorner<3, 3>() = W;
  X.bottomRightCorner<3, 3>() = W;
  X.bottomLeftCorner<3, 3>() << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return X;
}

}  // namespace

const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  detail::bodyInertias(model, data);
  detail::compositeInertias(model, data);
  detail::massMatrix(model, data);
  return data.M;
}

const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a) {
  detail::checkSize("rnea", "a", a.size(), model.nv);
  forwardKinematics(model, data, q, v);
  detail::bodyInertias(model, data);
  // body accelerations = drift + the accelerations due to a, plus gravity at the root
  data.f_W.col(0) = data.J_W.leftCols<6>() * a.head<6>() + detail::gravityAcceleration(model);
  for (int b = 1; b < data.nb; ++b) {
    const int k = model.bodies[b].idx_v;
    data.f_W.col(b) = data.f_W.col(model.bodies[b].parent) + data.J_W.col(k) * a[k] +
                      data.dJ_W.col(k) * v[k];
  }
  detail::accelerationsToSubtreeWrenches(model, data);
  detail::projectSubtreeWrenches(data, data.tau);
  return data.tau;
}

const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  forwardKinematics(model, data, q, v);
  detail::bodyInertias(model, data);
  const Vector6d ag = detail::gravityAcceleration(model);
  for (int b = 0; b < data.nb; ++b) data.f_W.col(b) = data.A_W.col(b) + ag;
  detail::accelerationsToSubtreeWrenches(model, data);
  detail::projectSubtreeWrenches(data, data.h);
  return data.h;
}

const Eigen::VectorXd& computeGeneralizedGravity(const Model& model, Data& data,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  detail::bodyInertias(model, data);
  // at rest every body's wrench is I_b (-g; 0); V = 0 kills the velocity product
  const Vector6d ag = detail::gravityAcceleration(model);
  for (int b = 0; b < data.nb; ++b) data.f_W.col(b) = data.I_W[b] * ag;
  for (int b = data.nb - 1; b > 0; --b) data.f_W.col(model.bodies[b].parent) += data.f_W.col(b);
  detail::projectSubtreeWrenches(data, data.g);
  return data.g;
}

void computeAllTerms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v) {
  forwardKinematics(model, data, q, v);
  detail::bodyInertias(model, data);
  detail::compositeInertias(model, data);
  detail::massMatrix(model, data);

  // velocity terms C v from the drift accelerations alone (no gravity): their subtree
  // wrenches also give the drift of the momentum, f_W.col(0) = d/dt (momentum about p_WRef)
  data.f_W = data.A_W;
  detail::accelerationsToSubtreeWrenches(model, data);
  detail::projectSubtreeWrenches(data, data.h);

  // gravity from the composites: the subtree below dof k weighs Ic (-g; 0)
  const Vector6d ag = detail::gravityAcceleration(model);
  for (int k = 0; k < data.nv; ++k) {
    data.g[k] = data.J_W.col(k).dot(data.Ic_W[data.dof_body[k]] * ag);
  }
  data.h += data.g;

  detail::centroidalMatrix(model, data);
  data.h_G.noalias() = data.A_G * v;
  data.v_WCom = data.h_G.head<3>() / data.mass;
  // d/dt of the angular momentum about the CoM: d/dt (k_ref - c x l) = dk_ref - c x dl,
  // since cdot x l = cdot x (m cdot) = 0
  const Eigen::Vector3d c = data.p_WCom - data.p_WRef;
  const Vector6d drift = data.f_W.col(0);
  data.dA_G_v.head<3>() = drift.head<3>();
  data.dA_G_v.tail<3>() = drift.tail<3>() - c.cross(drift.head<3>());
}

const Eigen::MatrixXd& computeCoriolisMatrix(const Model& model, Data& data,
                                             const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& v) {
  computeAllTerms(model, data, q, v);
  // composite of (V_b x*) I_b over each subtree
  for (int b = 0; b < data.nb; ++b) data.B_W[b].noalias() = crossForceMatrix(data.V_W.col(b)) * data.I_W[b].matrix();
  for (int b = data.nb - 1; b > 0; --b) data.B_W[model.bodies[b].parent] += data.B_W[b];

  // C(j, k) sums over the bodies below the deeper of the two dofs; j = k or an ancestor:
  //   C(j, k) = S_j . (Ic_k Sdot_k + B_k S_k),   C(k, j) = (Ic_k S_k) . Sdot_j + (B_k^T S_k) . S_j
  data.C.setZero();
  for (int k = 0; k < data.nv; ++k) {
    const int b = data.dof_body[k];
    const Vector6d w = data.Ic_W[b] * data.dJ_W.col(k) + data.B_W[b] * data.J_W.col(k);
    for (int j = k; j >= 0; j = data.dof_parent[j]) data.C(j, k) = data.J_W.col(j).dot(w);
    const Vector6d u = data.F_W.col(k);
    const Vector6d z = data.B_W[b].transpose() * data.J_W.col(k);
    for (int j = data.dof_parent[k]; j >= 0; j = data.dof_parent[j]) {
      data.C(k, j) = u.dot(data.dJ_W.col(j)) + z.dot(data.J_W.col(j));
    }
  }
  return data.C;
}

bool forwardDynamicsGeneralized(const Model& model, Data& data,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& v,
                                const Eigen::Ref<const Eigen::VectorXd>& f) {
  detail::checkSize("forwardDynamicsGeneralized", "f", f.size(), model.nv);
  detail::massAndBias(model, data, q, v);
  const bool ok = factorizeMassMatrix(model, data);
  data.qdd = f - data.h;
  solveMassInPlace(data, data.qdd);
  return ok;
}

bool forwardDynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& tau) {
  detail::checkSize("forwardDynamics", "tau", tau.size(), model.nj);
  detail::massAndBias(model, data, q, v);
  const bool ok = factorizeMassMatrix(model, data);
  data.qdd = -data.h;
  data.qdd.tail(model.nj) += tau;
  solveMassInPlace(data, data.qdd);
  return ok;
}

}  // namespace pushsim::control
