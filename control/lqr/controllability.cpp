#include "control/lqr/controllability.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

// the PBH rank test on the modes that `unstable` selects
template <typename Unstable>
std::vector<PbhMode> uncontrollableModes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const PbhDef& def, const char* who, Unstable unstable) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n) {
    throw std::invalid_argument(std::string(who) +
                                ": A must be square with as many rows as B");
  }
  std::vector<PbhMode> out;
  if (n == 0) return out;
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(A, false);
  const Eigen::VectorXcd lambda = eig.eigenvalues();
  const double a_norm = A.norm();
  const double b_norm = B.norm();
  Eigen::MatrixXcd P(n, n + B.cols());
  P.rightCols(B.cols()) = B.cast<std::complex<double>>();
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> l = lambda[i];
    if (!unstable(l, a_norm)) continue;
    // one of each conjugate pair is enough: the rank test gives the same answer
    if (l.imag() < 0.0) continue;
    P.leftCols(n) = A.cast<std::complex<double>>();
    P.leftCols(n).diagonal().array() -= l;
    const Eigen::BDCSVD<Eigen::MatrixXcd> svd(P);
    const double sigma = svd.singularValues()[n - 1];
    const double scale = a_norm + b_norm + std::abs(l);
    const double relative = scale > 0.0 ? sigma / scale : sigma;
    if (relative < def.rank_tolerance) out.push_back({l, relative});
  }
  return out;
}

}  // namespace

std::vector<PbhMode> unstabilizableModes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const PbhDef& def) {
  return uncontrollableModes(A, B, def, "unstabilizableModes",
                             [&](std::complex<double> l, double a_norm) {
                               return l.real() >= -def.axis_tolerance * (1.0 + a_norm);
                             });
}

std::vector<PbhMode> unstabilizableModesDiscrete(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                 const PbhDef& def) {
  return uncontrollableModes(A, B, def, "unstabilizableModesDiscrete",
                             [&](std::complex<double> l, double) {
                               return std::abs(l) >= 1.0 - def.axis_tolerance;
                             });
}

}  // namespace pushsim::control
