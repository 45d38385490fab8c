#include "control/hand/force_qp2_exact.hpp"

#include <limits>

#include "control/hand/friction_pyramid.hpp"
#include "control/hand/zmp_shift.hpp"

namespace pushsim::control {

namespace {

constexpr int kVars = 3;   // f_x, f_y, f_z
constexpr int kRows = 10;  // 6 pyramid + 2 x 2 slack box

HandStatus fromQp(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal: return HandStatus::Optimal;
    case QpStatus::Infeasible: return HandStatus::Infeasible;
    case QpStatus::InvalidInput: return HandStatus::InvalidInput;
    default: return HandStatus::SolverFailure;
  }
}

}  // namespace

Qp2ExactWorkspace makeQp2ExactWorkspace() {
  const QpDims dims{kVars, 0, kRows};
  return Qp2ExactWorkspace{makeQpProblem(dims), makeQpWorkspace(dims), makeQpResult(dims),
                           defaultQpSettings()};
}

HandForce solveQp2Exact(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                        const SlackBox& slack, const ContactCandidate& contact,
                        Qp2ExactWorkspace& w) {
  HandForce out;
  const char* field = checkHandInputs(def, com, dZ, contact);
  if (!field) field = checkSlackBox(slack);
  if (field) {
    out.status = HandStatus::InvalidInput;
    out.invalid_field = field;
    return out;
  }
  const double mg = def.mass * def.gravity;
  const double p_z = contact.p_WC.z();
  const Eigen::Vector2d A = contact.p_WC.head<2>() - zmpLipm(def, com) - dZ;
  QpProblem& qp = w.qp;

  const Eigen::Matrix3d& R = contact.R_CW;
  const Eigen::Vector3d k_diag(1.0, 1.0, def.kappa);
  qp.H.noalias() = 2.0 * R.transpose() * k_diag.asDiagonal() * R;
  qp.g.setZero();
  qp.C_in.setZero();
  writePyramidRows(contact, qp.C_in, qp.d_in, 0);
  for (int j = 0; j < 2; ++j) {
    const int row = 6 + 2 * j;
    qp.C_in(row, j) = p_z;
    qp.C_in(row, 2) = slack.lo(j) - A(j);
    qp.d_in(row) = mg * (dZ(j) + slack.lo(j));
    qp.C_in(row + 1, j) = -p_z;
    qp.C_in(row + 1, 2) = A(j) - slack.hi(j);
    qp.d_in(row + 1) = -mg * (dZ(j) + slack.hi(j));
  }
  const double inf = std::numeric_limits<double>::infinity();
  qp.lb.setConstant(-inf);
  qp.ub << inf, inf, mg - def.min_foot_load;

  solveQp(qp, w.settings, w.ws, w.result);
  out.status = fromQp(w.result.status);
  out.qp_iterations = w.result.iterations;
  if (out.status == HandStatus::InvalidInput) out.invalid_field = w.result.invalid_field;
  if (out.status != HandStatus::Optimal) return out;
  out.f_W = w.result.x;
  out.f_C.noalias() = R * out.f_W;
  const double f_z = out.f_W.z();
  out.S_z = (p_z * out.f_W.head<2>() - A * f_z - mg * dZ) / (mg - f_z);
  const Eigen::Vector3d& fc = out.f_C;
  out.cost = fc.x() * fc.x() + fc.y() * fc.y() + def.kappa * fc.z() * fc.z();
  return out;
}

}  // namespace pushsim::control
