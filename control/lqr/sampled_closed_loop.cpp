#include "control/lqr/sampled_closed_loop.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace pushsim::control {

double sampledSpectralRadius(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& K, double dt) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  if (A.cols() != n || B.rows() != n || K.rows() != m || K.cols() != n) {
    throw std::invalid_argument("sampledSpectralRadius: expected A n x n, B n x m, K m x n");
  }
  if (!(dt > 0.0)) throw std::invalid_argument("sampledSpectralRadius: dt must be > 0");
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt;
  M.topRightCorner(n, m) = B * dt;
  const Eigen::MatrixXd E = M.exp();
  const Eigen::MatrixXd closed = E.topLeftCorner(n, n) - E.topRightCorner(n, m) * K;
  return Eigen::EigenSolver<Eigen::MatrixXd>(closed, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace pushsim::control
