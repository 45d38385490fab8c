#include "control/controller/contact_wrench_guard.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

#include "control/model/kinematics.hpp"
#include "control/model/mass_factorization.hpp"

namespace pushsim::control {

const char* toString(WrenchGuardOutcome outcome) {
  switch (outcome) {
    case WrenchGuardOutcome::Off: return "off";
    case WrenchGuardOutcome::Satisfied: return "satisfied";
    case WrenchGuardOutcome::Corrected: return "corrected";
    case WrenchGuardOutcome::Infeasible: return "infeasible";
    case WrenchGuardOutcome::ModelError: return "model_error";
  }
  return "?";
}

namespace {

constexpr int kRowsPerSole = 11;
// relative pivot below which Jc counts as rank deficient (ContactLinearizationDef's default)
constexpr double kRankTolerance = 1e-10;

QpDims guardDims(const Model& model, const ContactWrenchGuard& guard) {
  return {model.nj, 0, kRowsPerSole * static_cast<int>(guard.soles.size())};
}

}  // namespace

ContactWrenchGuard makeContactWrenchGuard(const Model& model, const Eigen::VectorXd& q,
                                          const std::vector<std::string>& soles, bool enabled,
                                          const WrenchGuardLimits& limits) {
  const double margin = limits.margin, mu = limits.friction, rho = limits.torsion;
  if (!(mu > 0.0) || !std::isfinite(mu)) {
    throw std::invalid_argument("contact wrench guard: the friction coefficient must be > 0, got " +
                                std::to_string(mu));
  }
  if (!(rho >= 0.0) || !std::isfinite(rho)) {
    throw std::invalid_argument("contact wrench guard: the torsion radius must be >= 0, got " +
                                std::to_string(rho));
  }
  ContactWrenchGuard g;
  g.enabled = enabled;
  g.limits = limits;
  std::vector<ContactDef> defs;
  for (const std::string& sole : soles) {
    defs.push_back({sole, ContactType::Flat});
    g.soles.push_back(makeFootGuard(model, q, sole));
  }
  g.feet = makeContactSet(model, defs);
  if (g.enabled && g.feet.rows > 0) {
    // the guard predicts the foot wrenches from the torques; with a rank-deficient Jc at the
    // posture (two flat feet on legs without ankle roll: a squeeze no torque determines) the
    // prediction near it is dominated by an arbitrary squeeze, so the guard stays off and the
    // CoP clamp guards each foot alone
    Data data(model);
    ContactData cdata(model, g.feet);
    forwardKinematics(model, data, q);
    contactJacobian(model, data, g.feet, cdata);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(cdata.Jc.transpose());
    qr.setThreshold(kRankTolerance);
    if (qr.rank() < g.feet.rows) g.enabled = false;
  }
  g.effort = model.effortLimits();
  if (!(g.effort.array() > 0.0).all()) {
    throw std::invalid_argument("contact wrench guard: every joint needs an effort limit > 0 in the URDF");
  }
  const int rows = kRowsPerSole * static_cast<int>(soles.size());
  g.C = Eigen::MatrixXd::Zero(rows, g.feet.rows);
  g.d = Eigen::VectorXd::Zero(rows);
  for (std::size_t i = 0; i < g.soles.size(); ++i) {
    const FootGuard& s = g.soles[i];
    const double x_lo = s.x_min + margin, x_hi = s.x_max - margin;
    const double y_lo = s.y_min + margin, y_hi = s.y_max - margin;
    if (!(x_lo < x_hi && y_lo < y_hi)) {
      throw std::invalid_argument("contact wrench guard: cop_margin " + std::to_string(margin) +
                                  " m leaves nothing of the sole of '" + s.sole_frame + "'");
    }
    const Eigen::Matrix3d R_WS = s.X_WS.linear();
    const Eigen::RowVector3d s_x = R_WS.col(0).transpose();
    const Eigen::RowVector3d s_y = R_WS.col(1).transpose();
    const Eigen::RowVector3d s_z = R_WS.col(2).transpose();
    const int f = g.feet.contacts[i].row;  // force rows; the moment follows
    const int r = kRowsPerSole * static_cast<int>(i);
    g.C.block(r, f, 1, 3) = s_z;  // f_z >= min_force
    g.d[r] = limits.min_force;
    g.C.block(r + 1, f, 1, 3) = -x_lo * s_z;  // -n_y - x_lo f_z >= 0
    g.C.block(r + 1, f + 3, 1, 3) = -s_y;
    g.C.block(r + 2, f, 1, 3) = x_hi * s_z;   //  n_y + x_hi f_z >= 0
    g.C.block(r + 2, f + 3, 1, 3) = s_y;
    g.C.block(r + 3, f, 1, 3) = -y_lo * s_z;  //  n_x - y_lo f_z >= 0
    g.C.block(r + 3, f + 3, 1, 3) = s_x;
    g.C.block(r + 4, f, 1, 3) = y_hi * s_z;   // -n_x + y_hi f_z >= 0
    g.C.block(r + 4, f + 3, 1, 3) = -s_x;
    g.C.block(r + 5, f, 1, 3) = mu * s_z - s_x;  // mu f_z -/+ f_x >= 0
    g.C.block(r + 6, f, 1, 3) = mu * s_z + s_x;
    g.C.block(r + 7, f, 1, 3) = mu * s_z - s_y;  // mu f_z -/+ f_y >= 0
    g.C.block(r + 8, f, 1, 3) = mu * s_z + s_y;
    g.C.block(r + 9, f, 1, 3) = rho * s_z;  // rho f_z -/+ n_z >= 0
    g.C.block(r + 9, f + 3, 1, 3) = -s_z;
    g.C.block(r + 10, f, 1, 3) = rho * s_z;
    g.C.block(r + 10, f + 3, 1, 3) = s_z;
  }
  return g;
}

ContactWrenchGuardData::ContactWrenchGuardData(const Model& model, const ContactWrenchGuard& guard)
    : data(model),
      cdata(model, guard.feet),
      identity(Eigen::MatrixXd::Identity(guard.feet.rows, guard.feet.rows)),
      G_inv(Eigen::MatrixXd::Zero(guard.feet.rows, guard.feet.rows)),
      U(Eigen::MatrixXd::Zero(model.nv, guard.feet.rows)),
      F(Eigen::MatrixXd::Zero(guard.feet.rows, model.nj)),
      CF(Eigen::MatrixXd::Zero(guard.C.rows(), model.nj)),
      Minv_S(Eigen::MatrixXd::Zero(model.nv, model.nj)),
      GF(Eigen::MatrixXd::Zero(guard.feet.rows, model.nj)),
      H(Eigen::MatrixXd::Zero(model.nj, model.nj)),
      qp(makeQpProblem(guardDims(model, guard))),
      workspace(makeQpWorkspace(guardDims(model, guard))),
      result(makeQpResult(guardDims(model, guard))),
      warm(Eigen::VectorXi::Zero(model.nj)) {}

WrenchGuardOutcome applyContactWrenchGuard(const Model& model, const ContactWrenchGuard& guard,
                                           ContactWrenchGuardData& gd, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& v, Eigen::VectorXd& tau) {
  if (!guard.enabled) return WrenchGuardOutcome::Off;
  if (!contactDynamics(model, gd.data, guard.feet, gd.cdata, q, v, tau)) {
    return WrenchGuardOutcome::ModelError;
  }
  // slack of the rows at the commanded torques: C fc - d >= 0 wanted; d_in = d - C fc
  gd.qp.d_in.noalias() = -guard.C * gd.cdata.fc;
  gd.qp.d_in += guard.d;
  if ((gd.qp.d_in.array() <= 0.0).all()) return WrenchGuardOutcome::Satisfied;
  // F = -G^-1 Jc M^-1 S^T, transposed: -S M^-1 Jc^T G^-1 = -S L^-1 (D^-1 L^-T Jc^T) G^-1
  gd.G_inv = gd.cdata.G_llt.solve(gd.identity);
  gd.U.noalias() = gd.cdata.YD * gd.G_inv;
  for (Eigen::Index c = 0; c < gd.U.cols(); ++c) solveLInPlace(gd.data, gd.U.col(c));
  gd.F = -gd.U.bottomRows(model.nj).transpose();
  // in y = E^-1 dtau: min 1/2 |y|^2 s.t. (C F E) y >= d - C fc
  gd.CF.noalias() = guard.C * gd.F;
  gd.qp.C_in = gd.CF * guard.effort.asDiagonal();
  if (guard.acceleration_metric_regularization > 0.0) {
    // S Phi_c S^T = S M^-1 S^T - F^T G F (F = -S M^-1 Jc^T G^-1), with M^-1 from the factor
    const int nj = model.nj;
    gd.Minv_S.setZero();
    for (int j = 0; j < nj; ++j) {
      gd.Minv_S(6 + j, j) = 1.0;
      solveMassInPlace(gd.data, gd.Minv_S.col(j));
    }
    gd.GF.noalias() = gd.cdata.G * gd.F;
    gd.H = gd.Minv_S.bottomRows(nj);
    gd.H.noalias() -= gd.F.transpose() * gd.GF;
    gd.H = guard.effort.asDiagonal() * gd.H * guard.effort.asDiagonal();
    const double scale = gd.H.trace() / nj;
    gd.qp.H = (0.5 / scale) * (gd.H + gd.H.transpose());
    gd.qp.H.diagonal().array() += guard.acceleration_metric_regularization;
  } else {
    gd.qp.H.setIdentity();  // live tuning may have switched the metric off
  }
  solveQp(gd.qp, defaultQpSettings(), gd.workspace, gd.result,
          std::span<const int>(gd.warm.data(), static_cast<std::size_t>(gd.n_warm)));
  if (gd.result.status != QpStatus::Optimal) {
    gd.n_warm = 0;
    return WrenchGuardOutcome::Infeasible;
  }
  gd.n_warm = gd.result.n_active;
  gd.warm.head(gd.n_warm) = gd.result.active.head(gd.n_warm);
  tau += gd.result.x.cwiseProduct(guard.effort);
  return WrenchGuardOutcome::Corrected;
}

}  // namespace pushsim::control
