#include "control/wbc/id_qp.hpp"

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/so3.hpp"
#include "control/wbc/joint_stop_bounds.hpp"

namespace pushsim::control {
namespace {

constexpr int kRowsPerSole = kSoleWrenchRows + kSoleTorsionRows;  // 11
// the blocks of the stacked task rows (kIdQpTaskRows)
constexpr int kComRow = 0, kSwingRow = 3, kBaseRow = 9, kTorsoRow = 12, kHandRow = 15, kHandRotationRow = 18;

int standingCount(SupportState s) { return s == SupportState::Double ? 2 : 1; }

// the sole (0 left, 1 right) that stands i-th (the order of the wrench variables)
int standingSole(SupportState s, int i) {
  if (s == SupportState::Double) return i;
  return s == SupportState::Left ? 0 : 1;
}

void finiteAtLeast(double x, double lo, const std::string& name) {
  if (!(std::isfinite(x) && x >= lo)) {
    throw std::invalid_argument("id_qp: " + name + " must be finite and >= " + std::to_string(lo) +
                                ", got " + std::to_string(x));
  }
}

void finitePositive(double x, const std::string& name) {
  if (!(std::isfinite(x) && x > 0.0)) {
    throw std::invalid_argument("id_qp: " + name + " must be finite and > 0, got " + std::to_string(x));
  }
}

void validateTask(const IdQpTask& t, const std::string& name) {
  finiteAtLeast(t.weight, 0.0, name + ".weight");
  finiteAtLeast(t.kp, 0.0, name + ".kp");
  finiteAtLeast(t.kd, 0.0, name + ".kd");
}

int requireFrame(const Model& model, const std::string& name, const char* role) {
  const int f = model.findFrame(name);
  if (f < 0) {
    throw std::invalid_argument(std::string("id_qp: the robot '") + model.name + "' has no frame '" +
                                name + "' (" + role + ")");
  }
  return f;
}

// a* = a_ref + kd (v_ref - v) + kp e
template <typename A, typename B, typename C, typename D>
Eigen::Vector3d pd3(const IdQpTask& t, const A& a_ref, const B& v_ref, const C& v, const D& e) {
  return a_ref + t.kd * (v_ref - v) + t.kp * e;
}

void zeroOutputs(IdQpResult& r) {
  r.tau.setZero();
  r.qdd.setZero();
  for (int s = 0; s < 2; ++s) {
    r.wrench[s].setZero();
    r.p_SCop[s].setConstant(std::nan(""));
  }
  r.a_WCom_cmd.setZero();
  r.residual = {};
  r.iterations = 0;
  r.n_active = 0;
  r.warm_rows_kept = 0;
  r.warm_started = false;
  r.n_limits_active = 0;
  r.limits_relaxed = false;
  r.objective = 0.0;
}

}  // namespace

IdQpDef defaultIdQpDef() { return IdQpDef{}; }

void validateIdQpDef(const IdQpDef& def) {
  validateTask(def.com, "com");
  validateTask(def.swing, "swing");
  validateTask(def.base, "base");
  validateTask(def.torso, "torso");
  validateTask(def.hand, "hand");
  validateTask(def.hand_rotation, "hand_rotation");
  validateTask(def.posture, "posture");
  finitePositive(def.qdd_regularization, "qdd_regularization");
  finitePositive(def.wrench_regularization, "wrench_regularization");
  finitePositive(def.torsion, "torsion");
  finitePositive(def.effort_fraction, "effort_fraction");
  finiteAtLeast(def.stance_damping, 0.0, "stance_damping");
  finiteAtLeast(def.limit_braking, 0.0, "limit_braking");
  finitePositive(def.limit_step, "limit_step");
  for (Eigen::Index j = 0; j < def.posture_joint_weight.size(); ++j) {
    const double w = def.posture_joint_weight[j];
    if (!std::isnan(w) && !(std::isfinite(w) && w >= 0.0)) {
      throw std::invalid_argument("IdQpDef.posture_joint_weight[" + std::to_string(j) + "] must be >= 0 or NaN, got " +
                                  std::to_string(w));
    }
  }
  try {
    validateContactForceDistributionDef(def.contact);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("id_qp: contact: ") + e.what());
  }
  try {
    validateQpSettings(def.qp);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("id_qp: qp: ") + e.what());
  }
}

void validateIdQpDef(const IdQpDef& def, const IdQpModel& idm) {
  validateIdQpDef(def);
  if (def.posture_joint_weight.size() != 0 && def.posture_joint_weight.size() != idm.nj) {
    throw std::invalid_argument("id_qp: posture_joint_weight has " + std::to_string(def.posture_joint_weight.size()) +
                                " entries for " + std::to_string(idm.nj) + " joints");
  }
  for (int s = 0; s < 2; ++s) {
    const SoleRectangle& r = idm.feet.sole[s];
    const double m = def.contact.margin;
    if (!(r.x_min + m < r.x_max - m && r.y_min + m < r.y_max - m)) {
      throw std::invalid_argument("id_qp: contact.margin " + std::to_string(m) + " m leaves nothing of the " +
                                  (s == 0 ? "left" : "right") + " sole");
    }
  }
}

IdQpModel makeIdQpModel(const Model& model, const IdQpFrames& frames, const SoleRectangle& left_sole,
                        const SoleRectangle& right_sole) {
  IdQpModel idm;
  idm.nq = model.nq;
  idm.nv = model.nv;
  idm.nj = model.nj;
  idm.feet.sole_frame[0] = requireFrame(model, frames.left_sole, "left_sole");
  idm.feet.sole_frame[1] = requireFrame(model, frames.right_sole, "right_sole");
  if (idm.feet.sole_frame[0] == idm.feet.sole_frame[1]) {
    throw std::invalid_argument("id_qp: left_sole and right_sole are the same frame '" + frames.left_sole + "'");
  }
  const SoleRectangle* soles[2] = {&left_sole, &right_sole};
  for (int s = 0; s < 2; ++s) {
    const SoleRectangle& r = *soles[s];
    if (!(std::isfinite(r.x_min) && std::isfinite(r.x_max) && std::isfinite(r.y_min) &&
          std::isfinite(r.y_max) && r.x_min < r.x_max && r.y_min < r.y_max)) {
      throw std::invalid_argument(std::string("id_qp: the ") + (s == 0 ? "left" : "right") +
                                  " sole rectangle is empty or not finite");
    }
    idm.feet.sole[s] = r;
    idm.feet.p_SCentre[s] = r.center();
  }
  if (!frames.torso.empty()) idm.torso_frame = requireFrame(model, frames.torso, "torso");
  if (!frames.hand.empty()) {
    idm.hand_frame = requireFrame(model, frames.hand, "hand");
    idm.hand_attitude_dofs = Eigen::VectorXd::Ones(model.nv);
    if (!frames.hand_trunk.empty()) {
      // the joints from the hand's body inwards to the trunk frame's body
      const int trunk_body = model.frames[static_cast<std::size_t>(requireFrame(model, frames.hand_trunk, "hand_trunk"))].body;
      idm.hand_attitude_dofs.setZero();
      int b = model.frames[static_cast<std::size_t>(idm.hand_frame)].body;
      for (; b > 0 && b != trunk_body; b = model.bodies[static_cast<std::size_t>(b)].parent) {
        idm.hand_attitude_dofs[model.bodies[static_cast<std::size_t>(b)].idx_v] = 1.0;
      }
      if (b != trunk_body) {
        throw std::invalid_argument("id_qp: the hand frame '" + frames.hand + "' is not outwards of '" + frames.hand_trunk + "'");
      }
    }
  }
  idm.effort = model.effortLimits();
  idm.q_min = model.lowerLimits();
  idm.q_max = model.upperLimits();
  for (int j = 0; j < model.nj; ++j) {
    if (!(std::isfinite(idm.effort[j]) && idm.effort[j] > 0.0)) {
      throw std::invalid_argument("id_qp: joint '" + model.joint_names[static_cast<size_t>(j)] +
                                  "' has no effort limit > 0 in the URDF");
    }
  }
  idm.weight = model.total_mass * model.gravity_W.norm();
  if (!(idm.weight > 0.0)) throw std::invalid_argument("id_qp: the robot has no weight");
  return idm;
}

IdQpReferences holdReferences(const Model& model, const IdQpModel& idm, const Eigen::VectorXd& q) {
  if (q.size() != model.nq) throw std::invalid_argument("id_qp: holdReferences: q has the wrong size");
  Data d(model);
  forwardKinematics(model, d, q);
  IdQpReferences r;
  for (int s = 0; s < 2; ++s) r.targets.X_WSole[s] = framePlacement(model, d, idm.feet.sole_frame[s]);
  r.targets.p_WCom = centerOfMass(model, d, q);
  r.targets.quat_WBase = baseQuaternion(q);
  if (idm.torso_frame >= 0) {
    r.quat_WTorso = Eigen::Quaterniond(framePlacement(model, d, idm.torso_frame).linear());
  }
  if (idm.hand_frame >= 0) {
    const Eigen::Isometry3d X = framePlacement(model, d, idm.hand_frame);
    r.p_WHand = X.translation();
    r.quat_WHand = Eigen::Quaterniond(X.linear());
  }
  r.q_posture = q.tail(model.nj);
  r.v_posture = Eigen::VectorXd::Zero(model.nj);
  r.a_posture = Eigen::VectorXd::Zero(model.nj);
  return r;
}

QpDims idQpDims(const IdQpModel& idm, int standing_soles) {
  const int c = standing_soles;
  return {idm.nv + 6 * c, 6 + 6 * c, kRowsPerSole * c + 2 * idm.nj};
}

IdQpWorkspace::IdQpWorkspace(const Model& model, const IdQpModel& idm)
    : data(model),
      J_sole{Eigen::MatrixXd::Zero(6, model.nv), Eigen::MatrixXd::Zero(6, model.nv)},
      J_frame(Eigen::MatrixXd::Zero(6, model.nv)),
      T(Eigen::MatrixXd::Zero(kIdQpTaskRows, model.nv)),
      TW(Eigen::MatrixXd::Zero(kIdQpTaskRows, model.nv)),
      task_rhs(Eigen::VectorXd::Zero(kIdQpTaskRows)),
      task_weight(Eigen::VectorXd::Zero(kIdQpTaskRows)),
      task_residual(Eigen::VectorXd::Zero(kIdQpTaskRows)),
      a_posture(Eigen::VectorXd::Zero(model.nj)),
      h(Eigen::VectorXd::Zero(model.nv)),
      qp{makeQpProblem(idQpDims(idm, 1)), makeQpProblem(idQpDims(idm, 2))},
      qp_ws(makeQpWorkspace(idQpDims(idm, 2))),
      qp_result{makeQpResult(idQpDims(idm, 2)), makeQpResult(idQpDims(idm, 1)),
                makeQpResult(idQpDims(idm, 1))} {
  if (idm.nv != model.nv || idm.nj != model.nj) {
    throw std::invalid_argument("id_qp: the IdQpModel was built for another robot");
  }
  for (int s = 0; s < 2; ++s) Jdot_v_sole[s].setZero();
}

void resetIdQpWarmStart(IdQpWorkspace& ws) { ws.last_support = -1; }

const char* toString(IdQpStatus status) {
  switch (status) {
    case IdQpStatus::Ok: return "ok";
    case IdQpStatus::Infeasible: return "infeasible";
    case IdQpStatus::MaxIterations: return "max_iterations";
    case IdQpStatus::Failed: return "failed";
    case IdQpStatus::InvalidInput: return "invalid_input";
  }
  return "?";
}

IdQpResult makeIdQpResult(const Model& model) {
  IdQpResult r;
  r.tau = Eigen::VectorXd::Zero(model.nj);
  r.qdd = Eigen::VectorXd::Zero(model.nv);
  zeroOutputs(r);
  return r;
}

IdQpStatus solveIdQp(const Model& model, const IdQpModel& idm, const IdQpDef& def,
                     IdQpWorkspace& ws, SupportState support, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& v, const IdQpReferences& refs, IdQpResult& result) {
  const int nv = model.nv, nj = model.nj;
  ++ws.solves;
  result.support = support;
  // bad input is a status, not a throw: the caller falls back for this tick
  const bool sizes_ok = q.size() == model.nq && v.size() == nv && refs.q_posture.size() == nj &&
                        refs.v_posture.size() == nj && refs.a_posture.size() == nj &&
                        result.tau.size() == nj && result.qdd.size() == nv && idm.nv == nv;
  const bool hand_rotation_ok = refs.quat_WHand.coeffs().allFinite() && refs.w_WHand.allFinite() &&
                                refs.dw_WHand.allFinite();
  const bool torso_weight_ok =
      std::isnan(refs.torso_weight) || (std::isfinite(refs.torso_weight) && refs.torso_weight >= 0.0);
  if (!sizes_ok || !q.allFinite() || !v.allFinite() || !refs.f_WHand.allFinite() || !torso_weight_ok ||
      !hand_rotation_ok) {
    zeroOutputs(result);
    result.status = IdQpStatus::InvalidInput;
    result.qp_status = QpStatus::InvalidInput;
    ++ws.failures;
    ws.last_support = -1;
    return result.status;
  }

  // --- the model at the measured state: M, h, CoM terms, sole Jacobians and drifts -------
  Data& d = ws.data;
  computeAllTerms(model, d, q, v);
  for (int s = 0; s < 2; ++s) {
    frameJacobian(model, d, idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned, ws.J_sole[s]);
    ws.Jdot_v_sole[s] = frameJdotV(model, d, idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned);
  }

  // --- task rows T qdd ~ a* - Jdot v, weighted per row ------------------------------------
  Eigen::MatrixXd& T = ws.T;
  T.setZero();
  ws.task_rhs.setZero();
  ws.task_weight.setZero();
  const WholeBodyTargets& tg = refs.targets;
  {
    // CoM: m a_com = A_G,lin qdd + Adot_lin v (momentum.hpp)
    result.a_WCom_cmd = pd3(def.com, tg.a_WCom, tg.v_WCom, d.v_WCom, tg.p_WCom - d.p_WCom);
    if (def.com.weight > 0.0) {
      T.middleRows(kComRow, 3) = d.J_Com;
      ws.task_rhs.segment<3>(kComRow) = result.a_WCom_cmd - d.dA_G_v.head<3>() / d.mass;
      ws.task_weight.segment<3>(kComRow).setConstant(def.com.weight);
    }
  }
  if (support != SupportState::Double && def.swing.weight > 0.0) {
    // the swing sole's 6D pose: errors in world axes, (linear; angular)
    const int s = support == SupportState::Left ? 1 : 0;
    const Eigen::Isometry3d X = framePlacement(model, d, idm.feet.sole_frame[s]);
    Vector6d V;
    V.noalias() = ws.J_sole[s] * v;
    Vector6d e;
    e.head<3>() = tg.X_WSole[s].translation() - X.translation();
    e.tail<3>() = logSO3(tg.X_WSole[s].linear() * X.linear().transpose());
    const Vector6d a = tg.A_WSole[s] + def.swing.kd * (tg.V_WSole[s] - V) + def.swing.kp * e;
    T.middleRows(kSwingRow, 6) = ws.J_sole[s];
    ws.task_rhs.segment<6>(kSwingRow) = a - ws.Jdot_v_sole[s];
    ws.task_weight.segment<6>(kSwingRow).setConstant(def.swing.weight);
  }
  if (def.base.weight > 0.0) {
    // w_WB = R_WB w_B and d/dt (R_WB w_B) = R_WB dw_B: rows R_WB on v[3:6], no drift
    const Eigen::Matrix3d R_WB = baseQuaternion(q).toRotationMatrix();
    const Eigen::Vector3d w_W = R_WB * v.segment<3>(3);
    const Eigen::Vector3d e = logSO3(tg.quat_WBase.toRotationMatrix() * R_WB.transpose());
    T.block<3, 3>(kBaseRow, 3) = R_WB;
    ws.task_rhs.segment<3>(kBaseRow) = pd3(def.base, tg.dw_WBase, tg.w_WBase, w_W, e);
    ws.task_weight.segment<3>(kBaseRow).setConstant(def.base.weight);
  }
  const double torso_weight = std::isnan(refs.torso_weight) ? def.torso.weight : refs.torso_weight;
  if (idm.torso_frame >= 0 && torso_weight > 0.0) {
    frameJacobian(model, d, idm.torso_frame, ReferenceFrame::LocalWorldAligned, ws.J_frame);
    const Eigen::Matrix3d R = framePlacement(model, d, idm.torso_frame).linear();
    Eigen::Vector3d w;
    w.noalias() = ws.J_frame.bottomRows(3) * v;
    const Eigen::Vector3d drift =
        frameJdotV(model, d, idm.torso_frame, ReferenceFrame::LocalWorldAligned).tail<3>();
    const Eigen::Vector3d e = logSO3(refs.quat_WTorso.toRotationMatrix() * R.transpose());
    T.middleRows(kTorsoRow, 3) = ws.J_frame.bottomRows(3);
    ws.task_rhs.segment<3>(kTorsoRow) = pd3(def.torso, refs.dw_WTorso, refs.w_WTorso, w, e) - drift;
    ws.task_weight.segment<3>(kTorsoRow).setConstant(torso_weight);
  }
  // the hand's frame Jacobian, placement and drift, once for the position and attitude tasks
  // and the known force
  const bool hand_position = idm.hand_frame >= 0 && refs.hand_active && def.hand.weight > 0.0;
  const bool hand_attitude =
      idm.hand_frame >= 0 && refs.hand_rotation_active && def.hand_rotation.weight > 0.0;
  const bool hand_force = idm.hand_frame >= 0 && !refs.f_WHand.isZero(0.0);
  if (hand_position || hand_attitude || hand_force) {
    frameJacobian(model, d, idm.hand_frame, ReferenceFrame::LocalWorldAligned, ws.J_frame);
  }
  if (hand_position || hand_attitude) {
    const Eigen::Isometry3d X_WHand = framePlacement(model, d, idm.hand_frame);
    const Vector6d drift = frameJdotV(model, d, idm.hand_frame, ReferenceFrame::LocalWorldAligned);
    if (hand_position) {
      Eigen::Vector3d vh;
      vh.noalias() = ws.J_frame.topRows(3) * v;
      if (refs.hand_arm_only) {
        for (int c = 0; c < nv; ++c) T.block<3, 1>(kHandRow, c) = idm.hand_attitude_dofs[c] * ws.J_frame.block<3, 1>(0, c);
      } else {
        T.middleRows(kHandRow, 3) = ws.J_frame.topRows(3);
      }
      ws.task_rhs.segment<3>(kHandRow) =
          pd3(def.hand, refs.a_WHand, refs.v_WHand, vh, refs.p_WHand - X_WHand.translation()) - drift.head<3>();
      ws.task_weight.segment<3>(kHandRow).setConstant(def.hand.weight);
    }
    if (hand_attitude) {
      // the palm's attitude: the angular rows of its frame, as the torso's (CONTROL_NOTES
      // sec. 5.3's a* on a rotation vector in world axes)
      const Eigen::Matrix3d R = X_WHand.linear();
      Eigen::Vector3d w;
      w.noalias() = ws.J_frame.bottomRows(3) * v;
      const Eigen::Matrix3d R_ref = refs.quat_WHand.normalized().toRotationMatrix();
      Eigen::Vector3d e = logSO3(R_ref * R.transpose());
      Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
      if (refs.hand_normal_only) {
        // the rotation that takes the frame's z to the reference's, about an axis off z; rows and
        // right-hand side projected off z (the twist about it left to the other tasks)
        const Eigen::Vector3d z = R.col(2);
        e = quatLog(Eigen::Quaterniond::FromTwoVectors(z, R_ref.col(2)));
        P -= z * z.transpose();
      }
      for (int c = 0; c < nv; ++c) {  // column by column: fixed-size products, no allocation
        const Eigen::Vector3d col = ws.J_frame.block<3, 1>(3, c);
        T.block<3, 1>(kHandRotationRow, c) = idm.hand_attitude_dofs[c] * (P * col);
      }
      ws.task_rhs.segment<3>(kHandRotationRow).noalias() =
          P * (pd3(def.hand_rotation, refs.dw_WHand, refs.w_WHand, w, e) - drift.tail<3>());
      ws.task_weight.segment<3>(kHandRotationRow).setConstant(def.hand_rotation.weight);
    }
  }
  // the known hand force moves into the bias: M qdd + (h - J_h^T f) = S' tau + J_c^T f_c
  ws.h = d.h;
  if (hand_force) ws.h.noalias() -= ws.J_frame.topRows(3).transpose() * refs.f_WHand;
  // posture: the joint rows of qdd themselves
  ws.a_posture = refs.a_posture + def.posture.kd * (refs.v_posture - v.tail(nj)) +
                 def.posture.kp * (refs.q_posture - q.tail(nj));

  // --- the QP -----------------------------------------------------------------------------
  const int c = standingCount(support);
  QpProblem& p = ws.qp[c - 1];
  const int n = nv + 6 * c;
  const double W = idm.weight;  // wrench unit [N]

  // cost: H = T' diag(w) T + w_post S'S + eps I on qdd; the distribution cost on the wrenches
  ws.TW = ws.task_weight.asDiagonal() * T;
  p.H.setZero();
  p.H.topLeftCorner(nv, nv).noalias() = T.transpose() * ws.TW;
  p.H.diagonal().head(nv).array() += def.qdd_regularization;
  p.g.setZero();
  p.g.head(nv).noalias() -= ws.TW.transpose() * ws.task_rhs;
  if (def.posture_joint_weight.size() == nj) {
    for (int j = 0; j < nj; ++j) {
      const double wj = std::isnan(def.posture_joint_weight[j]) ? def.posture.weight : def.posture_joint_weight[j];
      p.H(6 + j, 6 + j) += wj;
      p.g[6 + j] -= wj * ws.a_posture[j];
    }
  } else {
    p.H.diagonal().segment(6, nj).array() += def.posture.weight;
    p.g.segment(6, nj) -= def.posture.weight * ws.a_posture;
  }

  p.A_eq.setZero();
  p.C_in.setZero();
  // floating-base rows of eq. 3.1: M_b qdd - W sum J_b^T f~ = -h_b
  p.A_eq.topLeftCorner(6, nv) = d.M.topRows(6);
  p.b_eq.head<6>() = -ws.h.head<6>();
  // joint rows give tau = M_j qdd + h_j - W sum J_j^T f~; effort rows on it, both signs
  const int r_eff = kRowsPerSole * c;
  p.C_in.block(r_eff, 0, nj, nv) = d.M.bottomRows(nj);
  for (int i = 0; i < c; ++i) {
    const int s = standingSole(support, i);
    const int col = nv + 6 * i;
    const Eigen::MatrixXd& J = ws.J_sole[s];
    p.A_eq.block(0, col, 6, 6) = -W * J.leftCols(6).transpose();
    // the sole held: J qdd = -Jdot v - k_s J v
    p.A_eq.block(6 + 6 * i, 0, 6, nv) = J;
    Vector6d Jv;
    Jv.noalias() = J * v;
    p.b_eq.segment<6>(6 + 6 * i) = -ws.Jdot_v_sole[s] - def.stance_damping * Jv;
    p.C_in.block(r_eff, col, nj, 6) = -W * J.rightCols(nj).transpose();
    // the sole's rows and cost, on the wrench in units of the weight (rows are homogeneous
    // but for the load row's right-hand side)
    const Eigen::Matrix3d R_WS = framePlacement(model, d, idm.feet.sole_frame[s]).linear();
    const int r = kRowsPerSole * i;
    soleWrenchRows(idm.feet.sole[s], R_WS, def.contact.min_force / W, def.contact.margin,
                   def.contact.friction, p.C_in.block(r, col, kSoleWrenchRows, 6),
                   p.d_in.segment(r, kSoleWrenchRows));
    soleTorsionRows(R_WS, def.torsion, p.C_in.block(r + kSoleWrenchRows, col, kSoleTorsionRows, 6),
                    p.d_in.segment(r + kSoleWrenchRows, kSoleTorsionRows));
    const Eigen::Vector2d& ctr = idm.feet.p_SCentre[s];
    const Eigen::Vector3d d_W = R_WS * Eigen::Vector3d(ctr.x(), ctr.y(), 0.0);
    p.H.block<6, 6>(col, col) = def.wrench_regularization * soleWrenchCost(def.contact, R_WS, d_W);
  }
  // C x >= -e - h_j  and  -C x >= -e + h_j
  p.d_in.segment(r_eff, nj) = -def.effort_fraction * idm.effort - ws.h.tail(nj);
  p.C_in.block(r_eff + nj, 0, nj, n) = -p.C_in.block(r_eff, 0, nj, n);
  p.d_in.segment(r_eff + nj, nj) = -def.effort_fraction * idm.effort + ws.h.tail(nj);

  // joint stops as bounds on the joints' qdd (the wrenches are never bounded)
  const bool limits = def.limit_braking > 0.0;
  for (int j = 0; j < nj; ++j) {
    const Body& b = model.bodies[static_cast<std::size_t>(j + 1)];
    JointAccelerationBounds bj;
    if (limits) {
      bj = jointStopBounds(q[b.idx_q], v[b.idx_v], idm.q_min[j], idm.q_max[j], def.limit_braking, def.limit_step);
    }
    p.lb[b.idx_v] = bj.lower;
    p.ub[b.idx_v] = bj.upper;
  }

  // warm start from the last solve in the same support state (its rows mean the same)
  QpResult& qr = ws.qp_result[static_cast<int>(support)];
  const bool warm = ws.last_support == static_cast<int>(support);
  const std::span<const int> warm_ids =
      warm ? std::span<const int>(qr.active.data(), static_cast<std::size_t>(qr.n_active))
           : std::span<const int>();
  solveQp(p, def.qp, ws.qp_ws, qr, warm_ids);
  result.limits_relaxed = false;
  if (limits && qr.status == QpStatus::Infeasible) {
    // the stops cannot all be kept with the contacts and the efforts: keep the rest, cold
    p.lb.head(nv).setConstant(-std::numeric_limits<double>::infinity());
    p.ub.head(nv).setConstant(std::numeric_limits<double>::infinity());
    solveQp(p, def.qp, ws.qp_ws, qr, std::span<const int>());
    result.limits_relaxed = true;
    ++ws.limit_relaxations;
  }

  result.qp_status = qr.status;
  switch (qr.status) {
    case QpStatus::Optimal: result.status = IdQpStatus::Ok; break;
    case QpStatus::Infeasible: result.status = IdQpStatus::Infeasible; break;
    case QpStatus::MaxIterations: result.status = IdQpStatus::MaxIterations; break;
    case QpStatus::NotPositiveDefinite:
    case QpStatus::InvalidInput: result.status = IdQpStatus::Failed; break;
  }
  if (result.status == IdQpStatus::Failed) {
    const Eigen::Vector3d a_com = result.a_WCom_cmd;
    zeroOutputs(result);
    result.a_WCom_cmd = a_com;
    ++ws.failures;
    ws.last_support = -1;
    return result.status;
  }

  // --- outputs: qdd, wrenches in newtons, the torques of the joint rows ----------------------
  result.qdd = qr.x.head(nv);
  result.tau.noalias() = d.M.bottomRows(nj) * result.qdd;
  result.tau += ws.h.tail(nj);
  for (int s = 0; s < 2; ++s) {
    result.wrench[s].setZero();
    result.p_SCop[s].setConstant(std::nan(""));
  }
  for (int i = 0; i < c; ++i) {
    const int s = standingSole(support, i);
    result.wrench[s] = W * qr.x.segment<6>(nv + 6 * i);
    result.tau.noalias() -= ws.J_sole[s].rightCols(nj).transpose() * result.wrench[s];
    result.p_SCop[s] = soleCop(result.wrench[s], framePlacement(model, d, idm.feet.sole_frame[s]).linear());
  }
  ws.task_residual.noalias() = T * result.qdd;
  ws.task_residual -= ws.task_rhs;
  result.residual.com = ws.task_residual.segment<3>(kComRow).norm();
  result.residual.swing = ws.task_residual.segment<6>(kSwingRow).norm();
  result.residual.base = ws.task_residual.segment<3>(kBaseRow).norm();
  result.residual.torso = ws.task_residual.segment<3>(kTorsoRow).norm();
  result.residual.hand = ws.task_residual.segment<3>(kHandRow).norm();
  result.residual.hand_rotation = ws.task_residual.segment<3>(kHandRotationRow).norm();
  result.residual.posture =
      def.posture.weight > 0.0 ? (result.qdd.tail(nj) - ws.a_posture).norm() : 0.0;
  result.iterations = qr.iterations;
  result.n_active = 0;
  result.n_limits_active = 0;
  const QpDims dims = dimsOf(p);
  for (int k = 0; k < qr.n_active; ++k) {
    if (qr.active[k] >= p.A_eq.rows()) ++result.n_active;
    if (qr.active[k] >= dims.n_eq + dims.n_in) ++result.n_limits_active;
  }
  result.warm_rows_kept = qr.warm_rows_kept;
  result.warm_started = warm;
  result.objective = qr.objective;

  if (result.status == IdQpStatus::Ok) {
    ws.last_support = static_cast<int>(support);
  } else {
    ++ws.failures;
    ws.last_support = -1;
  }
  return result.status;
}

}  // namespace pushsim::control
