#include "control/hand/force_qp2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/hand/friction_pyramid.hpp"
#include "control/hand/zmp_shift.hpp"

namespace pushsim::control {

namespace {

constexpr int kVars = 5;   // f_x, f_y, f_z, S_x, S_y
constexpr int kRows = 14;  // 6 pyramid + 2 x 4 McCormick

HandStatus fromQp(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal:
      return HandStatus::Optimal;
    case QpStatus::Infeasible:
      return HandStatus::Infeasible;
    case QpStatus::InvalidInput:
      return HandStatus::InvalidInput;
    default:
      return HandStatus::SolverFailure;
  }
}

}  // namespace

Qp2Workspace makeQp2Workspace() {
  const QpDims dims{kVars, 0, kRows};
  Qp2Workspace w{makeQpProblem(dims), makeQpWorkspace(dims), makeQpResult(dims),
                 defaultQpSettings()};
  return w;
}

Qp2Check qp2Check(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                  const SlackBox& slack, const ContactCandidate& contact,
                  const Eigen::Vector3d& f_W, const Eigen::Vector2d& S_relaxed) {
  const double mg = def.mass * def.gravity;
  const double p_z = contact.p_WC.z();
  const Eigen::Vector2d A = contact.p_WC.head<2>() - zmpLipm(def, com) - dZ;
  Qp2Check c;
  c.S_relaxed = S_relaxed;
  c.W = mg * (dZ + S_relaxed) + A * f_W.z() - p_z * f_W.head<2>();
  const Eigen::Vector2d gap = c.W - S_relaxed * f_W.z();  // W - S f_z per axis [N m]
  c.line_gap = gap.cwiseAbs().maxCoeff() / p_z;
  // the unrelaxed 5.17: p_z f_xy = A f_z + m g dZ + m g S - S f_z
  c.f_exact_W = f_W;
  c.f_exact_W.head<2>() += gap / p_z;
  c.pyramid_violation = pyramidViolation(contact, c.f_exact_W);
  const Eigen::Vector2d shift = zmpShift(def, com, contact.p_WC, f_W);
  c.zmp_error = (shift - (dZ + S_relaxed)).cwiseAbs().maxCoeff();
  c.S_consistent = shift - dZ;
  c.slack_box_violation = std::max(
      {0.0, (slack.lo - c.S_consistent).maxCoeff(), (c.S_consistent - slack.hi).maxCoeff()});
  return c;
}

Qp2Result solveQp2McCormick(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                            const SlackBox& slack, const ContactCandidate& contact,
                            Qp2Workspace& w) {
  Qp2Result out;
  const char* field = checkHandInputs(def, com, dZ, contact);
  if (!field) field = checkSlackBox(slack);
  if (field) {
    out.force.status = HandStatus::InvalidInput;
    out.force.invalid_field = field;
    return out;
  }
  const double mg = def.mass * def.gravity;
  const double p_z = contact.p_WC.z();
  const Eigen::Vector2d A = contact.p_WC.head<2>() - zmpLipm(def, com) - dZ;
  const VerticalRange fr = verticalForceRange(def, contact);
  QpProblem& qp = w.qp;

  // cost: f' R' K R f + eps |S|^2 (times 2 for the 1/2 of the QP form), no linear term
  const Eigen::Matrix3d& R = contact.R_CW;
  const Eigen::Vector3d k_diag(1.0, 1.0, def.kappa);
  qp.H.setZero();
  qp.H.topLeftCorner<3, 3>().noalias() = 2.0 * R.transpose() * k_diag.asDiagonal() * R;
  qp.H(3, 3) = 2.0 * def.slack_weight;
  qp.H(4, 4) = 2.0 * def.slack_weight;
  qp.g.setZero();

  qp.C_in.setZero();
  writePyramidRows(contact, qp.C_in, qp.d_in, 0);
  // McCormick rows, 4 per axis j (force column j, slack column 3 + j)
  for (int j = 0; j < 2; ++j) {
    const double s_lo = slack.lo(j);
    const double s_hi = slack.hi(j);
    const double mg_dz = mg * dZ(j);
    const double lower[2][2] = {{s_lo, fr.lo}, {s_hi, fr.hi}};
    const double upper[2][2] = {{s_hi, fr.lo}, {s_lo, fr.hi}};
    int row = 6 + 4 * j;
    for (const auto& sp : lower) {
      qp.C_in(row, j) = -p_z;
      qp.C_in(row, 2) = A(j) - sp[0];
      qp.C_in(row, 3 + j) = mg - sp[1];
      qp.d_in(row) = -mg_dz - sp[0] * sp[1];
      ++row;
    }
    for (const auto& sp : upper) {
      qp.C_in(row, j) = p_z;
      qp.C_in(row, 2) = sp[0] - A(j);
      qp.C_in(row, 3 + j) = sp[1] - mg;
      qp.d_in(row) = sp[0] * sp[1] + mg_dz;
      ++row;
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  qp.lb << -inf, -inf, fr.lo, slack.lo(0), slack.lo(1);
  qp.ub << inf, inf, fr.hi, slack.hi(0), slack.hi(1);

  solveQp(qp, w.settings, w.ws, w.result);
  out.force.status = fromQp(w.result.status);
  out.force.qp_iterations = w.result.iterations;
  if (out.force.status == HandStatus::InvalidInput)
    out.force.invalid_field = w.result.invalid_field;
  if (out.force.status != HandStatus::Optimal) return out;
  out.force.f_W = w.result.x.head<3>();
  out.force.f_C.noalias() = R * out.force.f_W;
  const Eigen::Vector3d& fc = out.force.f_C;
  out.force.cost = fc.x() * fc.x() + fc.y() * fc.y() + def.kappa * fc.z() * fc.z();
  out.check = qp2Check(def, com, dZ, slack, contact, out.force.f_W, w.result.x.segment<2>(3));
  out.force.S_z = out.check.S_consistent;
  return out;
}

}  // namespace pushsim::control
