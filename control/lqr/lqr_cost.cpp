#include "control/lqr/lqr_cost.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"

namespace pushsim::control {
namespace {

void checkWeights(const Eigen::Ref<const Eigen::VectorXd>& w, const char* name) {
  if (!w.allFinite() || (w.array() < 0.0).any()) {
    throw std::invalid_argument(std::string("LQR cost: the weights '") + name +
                                "' must be finite and >= 0");
  }
}

template <int N>
void checkPsd(const Eigen::Matrix<double, N, N>& W, const char* name) {
  const bool symmetric = (W - W.transpose()).norm() <= 1e-12 * W.norm();
  const bool finite = W.allFinite();
  if (!finite || !symmetric ||
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>>(W).eigenvalues().minCoeff() <
          -1e-12 * W.norm()) {
    throw std::invalid_argument(std::string("LQR cost: ") + name +
                                " must be symmetric positive semidefinite");
  }
}

}  // namespace

Eigen::MatrixXd plainLqrCost(const Model& model, const PlainLqrWeights& w) {
  const int nv = model.nv;
  const int nj = model.nj;
  if (w.joint_position.size() != nj || w.joint_velocity.size() != nj) {
    throw std::invalid_argument("LQR cost: joint weights must have one entry per joint (" +
                                std::to_string(nj) + ")");
  }
  checkWeights(w.base_position, "base_position");
  checkWeights(w.base_orientation, "base_orientation");
  checkWeights(w.joint_position, "joint_position");
  checkWeights(w.base_linear_velocity, "base_linear_velocity");
  checkWeights(w.base_angular_velocity, "base_angular_velocity");
  checkWeights(w.joint_velocity, "joint_velocity");
  Eigen::VectorXd d(2 * nv);
  d << w.base_position, w.base_orientation, w.joint_position, w.base_linear_velocity,
      w.base_angular_velocity, w.joint_velocity;
  return d.asDiagonal();
}

Eigen::MatrixXd momentumLqrCost(const Model& model, Data& data, const Eigen::VectorXd& q0,
                                const MomentumLqrWeights& w) {
  if (q0.size() != model.nq) throw std::invalid_argument("LQR cost: q0 must have nq entries");
  checkPsd<3>(w.Q_com, "Q_com");
  checkPsd<6>(w.Q_G, "Q_G");
  const int nv = model.nv;
  const Matrix6Xd& A_G = computeCentroidalMomentumMatrix(model, data, q0);
  const double mass = data.mass;
  const Eigen::Matrix3Xd A_G1 = A_G.topRows<3>();
  Eigen::MatrixXd Q = plainLqrCost(model, w.Q_R);
  Q.topLeftCorner(nv, nv) += A_G1.transpose() * w.Q_com * A_G1 / (mass * mass);  // (3.27)
  Q.bottomRightCorner(nv, nv) += A_G.transpose() * w.Q_G * A_G;                 // (3.29)
  return 0.5 * (Q + Q.transpose());
}

void addFrameLqrCost(const Model& model, Data& data, const Eigen::VectorXd& q0,
                     const FrameLqrWeights& w, Eigen::MatrixXd& Q) {
  const int nv = model.nv;
  if (q0.size() != model.nq) throw std::invalid_argument("LQR cost: q0 must have nq entries");
  if (Q.rows() != 2 * nv || Q.cols() != 2 * nv) throw std::invalid_argument("LQR cost: Q must be 2nv x 2nv");
  const int frame = model.findFrame(w.frame);
  if (frame < 0) throw std::invalid_argument("LQR cost: unknown frame '" + w.frame + "'");
  checkWeights(w.pose, "frame pose");
  checkWeights(w.rate, "frame rate");
  forwardKinematics(model, data, q0);
  Eigen::MatrixXd J(6, nv);
  frameJacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J);
  Q.topLeftCorner(nv, nv) += J.transpose() * w.pose.asDiagonal() * J;
  Q.bottomRightCorner(nv, nv) += J.transpose() * w.rate.asDiagonal() * J;
}

}  // namespace pushsim::control
