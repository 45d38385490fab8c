#include "control/walking/feedforward_torque.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cassert>
#include <cmath>

#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"

namespace pushsim::control {
namespace {

constexpr int kRowsPerSole = kSoleWrenchRows;  // sole_wrench.hpp

}  // namespace

const char* toString(FeedforwardStatus status) {
  switch (status) {
    case FeedforwardStatus::Ok: return "ok";
    case FeedforwardStatus::LeastSquares: return "least_squares";
    case FeedforwardStatus::Singular: return "singular";
  }
  return "?";
}

FeedforwardData::FeedforwardData(const Model& model)
    : data(model),
      J{Eigen::MatrixXd::Zero(6, model.nv), Eigen::MatrixXd::Zero(6, model.nv)},
      qp(makeQpProblem({12, 6, 2 * kRowsPerSole})),
      qp_ws(makeQpWorkspace({12, 6, 2 * kRowsPerSole})),
      qp_result(makeQpResult({12, 6, 2 * kRowsPerSole})) {
  f[0].setZero();
  f[1].setZero();
}

FeedforwardStatus computeFeedforwardTorque(const Model& model, const FeedforwardModel& ff,
                                           const ContactForceDistributionDef& def,
                                           FeedforwardData& ws, const bool support[2],
                                           const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                           const Eigen::VectorXd& a, Eigen::VectorXd& tau) {
  assert(support[0] || support[1]);
  Data& d = ws.data;
  rnea(model, d, q, v, a);  // also the kinematics of (q, v)
  const Vector6d base = d.tau.head<6>();
  FeedforwardStatus status = FeedforwardStatus::Ok;
  for (int s = 0; s < 2; ++s) {
    ws.f[s].setZero();
    if (support[s]) frameJacobian(model, d, ff.sole_frame[s], ReferenceFrame::LocalWorldAligned, ws.J[s]);
  }

  if (support[0] != support[1]) {
    // one sole: its wrench is the net wrench
    const int s = support[0] ? 0 : 1;
    const Eigen::Matrix<double, 6, 6> Jb_T = ws.J[s].leftCols<6>().transpose();
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(Jb_T);
    if (!lu.isInvertible()) return FeedforwardStatus::Singular;
    ws.f[s] = lu.solve(base);
  } else {
    QpProblem& p = ws.qp;
    p.H.setZero();
    p.g.setZero();
    for (int s = 0; s < 2; ++s) {
      const Eigen::Isometry3d X_WS = framePlacement(model, d, ff.sole_frame[s]);
      const Eigen::Matrix3d R_WS = X_WS.linear();
      const Eigen::Vector2d& c = ff.p_SCentre[s];
      const Eigen::Vector3d d_W = R_WS * Eigen::Vector3d(c.x(), c.y(), 0.0);
      p.H.block<6, 6>(6 * s, 6 * s) = soleWrenchCost(def, R_WS, d_W);
      p.A_eq.block<6, 6>(0, 6 * s) = ws.J[s].leftCols<6>().transpose();
      p.C_in.block(kRowsPerSole * s, 6 * s, kRowsPerSole, 6).setZero();
      soleWrenchRows(ff.sole[s], R_WS, def.min_force, def.margin, def.friction,
                     p.C_in.block(kRowsPerSole * s, 6 * s, kRowsPerSole, 6),
                     p.d_in.segment(kRowsPerSole * s, kRowsPerSole));
      p.C_in.block(kRowsPerSole * s, 6 * (1 - s), kRowsPerSole, 6).setZero();
    }
    p.b_eq = base;
    QpResult& r = ws.qp_result;
    const int n_warm = r.n_active;
    solveQp(p, defaultQpSettings(), ws.qp_ws, r, std::span<const int>(r.active.data(), static_cast<size_t>(n_warm)));
    if (r.status == QpStatus::Optimal) {
      ws.f[0] = r.x.head<6>();
      ws.f[1] = r.x.tail<6>();
    } else {
      // the cost-weighted minimum-norm split of the base rows alone
      status = FeedforwardStatus::LeastSquares;
      r.n_active = 0;
      const Eigen::Matrix<double, 12, 12> H = p.H;
      const Eigen::Matrix<double, 6, 12> A = p.A_eq;
      const Eigen::LDLT<Eigen::Matrix<double, 12, 12>> H_ldlt(H);
      const Eigen::Matrix<double, 12, 6> HiAt = H_ldlt.solve(A.transpose());
      const Eigen::Matrix<double, 6, 6> S = A * HiAt;
      const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(S);
      if (!lu.isInvertible()) return FeedforwardStatus::Singular;
      const Eigen::Matrix<double, 12, 1> x = HiAt * lu.solve(base);
      ws.f[0] = x.head<6>();
      ws.f[1] = x.tail<6>();
    }
  }

  tau = d.tau.tail(model.nj);
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), N_O = Eigen::Vector3d::Zero();
  for (int s = 0; s < 2; ++s) {
    if (!support[s]) continue;
    tau.noalias() -= ws.J[s].rightCols(model.nj).transpose() * ws.f[s];
    const Eigen::Vector3d o = framePlacement(model, d, ff.sole_frame[s]).translation();
    F += ws.f[s].head<3>();
    N_O += ws.f[s].tail<3>() + o.cross(ws.f[s].head<3>());
  }
  // ZMP on the ground plane z = 0 of the net wrench
  ws.p_WZmp = F.z() > 0.0 ? Eigen::Vector2d(-N_O.y() / F.z(), N_O.x() / F.z())
                          : Eigen::Vector2d::Constant(std::nan(""));
  return status;
}

}  // namespace pushsim::control
