#include "control/model/weight_shift_posture.hpp"

#include <Eigen/QR>
#include <stdexcept>

#include "control/model/configuration.hpp"
#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/so3.hpp"

namespace pushsim::control {
namespace {

// joints (0..nj-1) on the paths from the base to the bodies of the frames
std::vector<bool> legJoints(const Model& model, const std::vector<int>& frames) {
  std::vector<bool> leg(static_cast<size_t>(model.nj), false);
  for (const int f : frames) {
    for (const int j : model.chainJoints(f)) leg[static_cast<size_t>(j)] = true;
  }
  return leg;
}

}  // namespace

WeightShiftResult weightShiftPosture(const Model& model, const Eigen::VectorXd& q0,
                                     const std::vector<std::string>& soles,
                                     const std::vector<Eigen::Vector3d>& sole_offsets_W,
                                     const Eigen::Vector3d& p_WCom, double tolerance,
                                     int max_iterations) {
  if (q0.size() != model.nq) throw std::invalid_argument("weightShiftPosture: q0 must have nq entries");
  if (soles.size() != sole_offsets_W.size()) {
    throw std::invalid_argument("weightShiftPosture: one offset per sole");
  }
  if (!p_WCom.allFinite()) throw std::invalid_argument("weightShiftPosture: the CoM target is not finite");
  std::vector<int> frames;
  for (const std::string& s : soles) {
    const int f = model.findFrame(s);
    if (f < 0) throw std::invalid_argument("weightShiftPosture: unknown sole frame '" + s + "'");
    frames.push_back(f);
  }
  const std::vector<bool> leg = legJoints(model, frames);
  std::vector<int> held;
  for (int j = 0; j < model.nj; ++j) {
    if (!leg[static_cast<size_t>(j)]) held.push_back(j);
  }

  Data data(model);
  forwardKinematics(model, data, q0);
  std::vector<Eigen::Isometry3d> X_WS_target;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (!sole_offsets_W[i].allFinite()) {
      throw std::invalid_argument("weightShiftPosture: the offset of '" + soles[i] + "' is not finite");
    }
    Eigen::Isometry3d X = framePlacement(model, data, frames[i]);
    X.translation() += sole_offsets_W[i];
    X_WS_target.push_back(X);
  }
  const Eigen::Quaterniond q_WB0 = baseQuaternion(q0);

  const int n_soles = static_cast<int>(frames.size());
  const int rows = 6 * n_soles + 6 + static_cast<int>(held.size());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows, model.nv);
  Eigen::MatrixXd J_frame(6, model.nv);
  Eigen::VectorXd r(rows);
  WeightShiftResult out;
  out.q = q0;
  for (out.iterations = 0;; ++out.iterations) {
    forwardKinematics(model, data, out.q);
    J.setZero();
    int k = 0;
    for (int i = 0; i < n_soles; ++i, k += 6) {
      const Eigen::Isometry3d X = framePlacement(model, data, frames[static_cast<size_t>(i)]);
      const Eigen::Isometry3d& T = X_WS_target[static_cast<size_t>(i)];
      frameJacobian(model, data, frames[static_cast<size_t>(i)], ReferenceFrame::LocalWorldAligned, J_frame);
      J.middleRows(k, 6) = J_frame;
      r.segment<3>(k) = X.translation() - T.translation();
      r.segment<3>(k + 3) = logSO3(X.linear() * T.linear().transpose());
    }
    jacobianCenterOfMass(model, data, out.q);
    J.middleRows(k, 3) = data.J_Com;
    r.segment<3>(k) = data.p_WCom - p_WCom;
    k += 3;
    J.block(k, 3, 3, 3).setIdentity();  // the base's angular velocity is in base axes
    r.segment<3>(k) = quatLog(q_WB0.conjugate() * baseQuaternion(out.q));
    k += 3;
    for (const int j : held) {
      J(k, 6 + j) = 1.0;
      r[k] = out.q[7 + j] - q0[7 + j];
      ++k;
    }
    out.residual = r.norm();
    out.converged = out.residual <= tolerance;
    if (out.converged || out.iterations >= max_iterations) return out;
    const Eigen::VectorXd dv = J.colPivHouseholderQr().solve(-r);
    integrate(model, out.q, dv, 1.0, out.q);
  }
}

}  // namespace pushsim::control
