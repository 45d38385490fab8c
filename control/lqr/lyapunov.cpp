#include "control/lqr/lyapunov.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace pushsim::control {
namespace {

double norm1(const Eigen::MatrixXd& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

}  // namespace

LyapunovResult solveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                             const LyapunovDef& def) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || C.rows() != n || C.cols() != n) {
    throw std::invalid_argument("solveLyapunov: A must be square and C of the same size");
  }
  LyapunovResult out;
  if (n == 0) {
    out.converged = true;
    out.X.resize(0, 0);
    return out;
  }
  Eigen::MatrixXd Ak = A;
  Eigen::MatrixXd Ck = C;
  Eigen::MatrixXd Ainv(n, n), next(n, n);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(n);
  bool scaling = true;
  const double identity_tol = 1e-8;  // how close to -I the limit must be to count as converged
  for (int it = 1; it <= def.max_iterations; ++it) {
    lu.compute(Ak);
    const Eigen::VectorXd u = lu.matrixLU().diagonal().cwiseAbs();
    if (!(u.minCoeff() > 1e-300) || !(u.minCoeff() > 1e-14 * u.maxCoeff())) {
      out.iterations = it;
      return out;  // singular iterate: an eigenvalue on the imaginary axis
    }
    Ainv = lu.inverse();
    double c = 1.0;
    if (scaling) c = std::exp(u.array().log().sum() / static_cast<double>(n));
    next = (Ak / c + c * Ainv) * 0.5;
    Ck = (Ck / c + c * (Ainv.transpose() * Ck * Ainv)) * 0.5;
    const double change = norm1(next - Ak) / std::max(1.0, norm1(next));
    Ak.swap(next);
    out.iterations = it;
    if (!Ak.allFinite() || !Ck.allFinite()) return out;
    if (change < 1e-2) scaling = false;
    if (change < def.tolerance || norm1(Ak + Eigen::MatrixXd::Identity(n, n)) < def.tolerance) {
      break;
    }
  }
  out.X = 0.5 * Ck;
  out.converged = norm1(Ak + Eigen::MatrixXd::Identity(n, n)) < identity_tol;
  const Eigen::MatrixXd R = A.transpose() * out.X + out.X * A + C;
  const double scale = 2.0 * A.norm() * out.X.norm() + C.norm();
  out.residual = scale > 0.0 ? R.norm() / scale : R.norm();
  return out;
}

}  // namespace pushsim::control
