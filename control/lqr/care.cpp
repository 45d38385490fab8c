#include "control/lqr/care.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <limits>

#include "control/lqr/controllability.hpp"
#include "control/lqr/lyapunov.hpp"

namespace pushsim::control {
namespace {

double norm1(const Eigen::MatrixXd& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

std::string complexText(std::complex<double> z) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g%+.6gi", z.real(), z.imag());
  return buf;
}

// the residual of the CARE and its relative size (see CareResult::residual)
struct Residual {
  Eigen::MatrixXd R;
  double abs = 0.0;
  double rel = 0.0;
};

Residual careResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& S) {
  Residual r;
  const Eigen::MatrixXd AtS = A.transpose() * S;
  const Eigen::MatrixXd lin = AtS + AtS.transpose();
  const Eigen::MatrixXd quad = S * G * S;
  r.R = lin - quad + Q;
  r.R = 0.5 * (r.R + r.R.transpose());
  r.abs = r.R.norm();
  const double scale = Q.norm() + lin.norm() + quad.norm();
  r.rel = scale > 0.0 ? r.abs / scale : r.abs;
  return r;
}

// explains a failure with the PBH tests: unstabilizable modes, then modes on the imaginary
// axis that the cost does not see (these put eigenvalues of H on the axis)
void diagnose(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
              CareStatus fallback, const std::string& what, CareResult& out) {
  const PbhDef pbh;
  const std::vector<PbhMode> unstab = unstabilizableModes(A, B, pbh);
  if (!unstab.empty()) {
    out.status = CareStatus::NotStabilizable;
    out.message = "(A, B) is not stabilizable: " + std::to_string(unstab.size()) +
                  " mode(s) with Re >= 0 cannot be moved by the inputs, e.g. lambda = " +
                  complexText(unstab.front().eigenvalue) + " (PBH relative sigma_min " +
                  std::to_string(unstab.front().sigma_min) + ")";
    return;
  }
  const double axis = pbh.axis_tolerance * (1.0 + A.norm());
  for (const PbhMode& mode : unstabilizableModes(A.transpose(), Q, pbh)) {
    if (std::abs(mode.eigenvalue.real()) <= axis) {
      out.status = CareStatus::NotDetectable;
      out.message = "(A, Q) is not detectable: the mode lambda = " + complexText(mode.eigenvalue) +
                    " on the imaginary axis has no cost, so no stabilizing solution exists";
      return;
    }
  }
  out.status = fallback;
  out.message = what;
}

}  // namespace

const char* toString(CareStatus status) {
  switch (status) {
    case CareStatus::Ok: return "ok";
    case CareStatus::BadSize: return "bad_size";
    case CareStatus::RNotPositiveDefinite: return "r_not_positive_definite";
    case CareStatus::QNotPositiveSemidefinite: return "q_not_positive_semidefinite";
    case CareStatus::NotStabilizable: return "not_stabilizable";
    case CareStatus::NotDetectable: return "not_detectable";
    case CareStatus::NoConvergence: return "no_convergence";
    case CareStatus::NotStabilizing: return "not_stabilizing";
  }
  return "unknown";
}

CareResult solveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const CareDef& def) {
  CareResult out;
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  out.residual = std::numeric_limits<double>::infinity();
  out.residual_abs = out.residual;
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m ||
      R.cols() != m || n == 0 || m == 0) {
    out.status = CareStatus::BadSize;
    out.message = "expected A n x n, B n x m, Q n x n, R m x m with n, m > 0";
    return out;
  }
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    out.status = CareStatus::BadSize;
    out.message = "A, B, Q and R must be finite";
    return out;
  }

  // R = R^T > 0, Q = Q^T >= 0
  if ((R - R.transpose()).norm() > 1e-12 * R.norm()) {
    out.status = CareStatus::RNotPositiveDefinite;
    out.message = "R is not symmetric";
    return out;
  }
  const Eigen::LLT<Eigen::MatrixXd> r_llt(R);
  if (r_llt.info() != Eigen::Success || !(r_llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0.0)) {
    out.status = CareStatus::RNotPositiveDefinite;
    out.message = "R is not positive definite";
    return out;
  }
  if ((Q - Q.transpose()).norm() > 1e-12 * Q.norm()) {
    out.status = CareStatus::QNotPositiveSemidefinite;
    out.message = "Q is not symmetric";
    return out;
  }
  const double q_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q, Eigen::EigenvaluesOnly)
                           .eigenvalues()
                           .minCoeff();
  if (q_min < -def.psd_tolerance * Q.norm()) {
    out.status = CareStatus::QNotPositiveSemidefinite;
    out.message = "Q has the negative eigenvalue " + std::to_string(q_min);
    return out;
  }

  const Eigen::MatrixXd RinvBt = r_llt.solve(B.transpose());  // m x n
  Eigen::MatrixXd G = B * RinvBt;
  G = 0.5 * (G + G.transpose());

  // 1. sign function of the Hamiltonian
  const Eigen::Index N = 2 * n;
  Eigen::MatrixXd W(N, N);
  W << A, -G, -Q, -A.transpose();
  Eigen::MatrixXd Winv(N, N), next(N, N);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(N);
  bool scaling = true;
  bool converged = false;
  double previous_change = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= def.max_sign_iterations; ++it) {
    out.sign_iterations = it;
    lu.compute(W);
    const Eigen::VectorXd u = lu.matrixLU().diagonal().cwiseAbs();
    if (!(u.minCoeff() > 1e-14 * u.maxCoeff())) break;  // eigenvalue on the imaginary axis
    Winv = lu.inverse();
    double c = 1.0;
    if (scaling) c = std::exp(u.array().log().sum() / static_cast<double>(N));
    next = (W / c + c * Winv) * 0.5;
    const double change = norm1(next - W) / norm1(next);
    W.swap(next);
    if (!W.allFinite()) break;
    if (change < def.sign_tolerance) {
      converged = true;
      break;
    }
    // rounding level reached before the tolerance: step 2 takes it from here
    if (!scaling && change < 1e-6 && change > 0.5 * previous_change) {
      converged = true;
      break;
    }
    if (change < 1e-2) scaling = false;
    previous_change = change;
  }
  if (!converged) {
    diagnose(A, B, Q, CareStatus::NoConvergence,
             "the sign iteration of the Hamiltonian did not converge (eigenvalues on or near the "
             "imaginary axis)",
             out);
    return out;
  }
  Eigen::MatrixXd lhs(N, n), rhs(N, n);
  lhs << W.topRightCorner(n, n), W.bottomRightCorner(n, n) + Eigen::MatrixXd::Identity(n, n);
  rhs << W.topLeftCorner(n, n) + Eigen::MatrixXd::Identity(n, n), W.bottomLeftCorner(n, n);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(lhs);
  if (qr.rank() < n) {
    diagnose(A, B, Q, CareStatus::NoConvergence,
             "the stable invariant subspace of the Hamiltonian is not a graph [I; S]", out);
    return out;
  }
  Eigen::MatrixXd S = qr.solve(-rhs);
  S = 0.5 * (S + S.transpose());

  // 2. Newton refinement in defect-correction form
  Residual res = careResidual(A, G, Q, S);
  for (int it = 0; it < def.max_newton_iterations && res.rel > def.residual_tolerance; ++it) {
    const Eigen::MatrixXd Ac = A - B * (RinvBt * S);
    const LyapunovResult lyap = solveLyapunov(Ac, res.R);
    if (!lyap.converged) break;
    Eigen::MatrixXd S_next = S + lyap.X;
    S_next = 0.5 * (S_next + S_next.transpose());
    Residual res_next = careResidual(A, G, Q, S_next);
    ++out.newton_iterations;
    if (!(res_next.rel < res.rel)) break;  // rounding level reached
    S.swap(S_next);
    res = std::move(res_next);
  }

  // 3. checks
  out.S = S;
  out.K = RinvBt * S;
  out.residual = res.rel;
  out.residual_abs = res.abs;
  out.closed_loop_eigenvalues =
      Eigen::EigenSolver<Eigen::MatrixXd>(A - B * out.K, false).eigenvalues();
  out.max_real_eigenvalue = out.closed_loop_eigenvalues.real().maxCoeff();
  if (!S.allFinite() || !(out.max_real_eigenvalue < 0.0)) {
    diagnose(A, B, Q, CareStatus::NotStabilizing,
             "A - B K has the eigenvalue real part " + std::to_string(out.max_real_eigenvalue) +
                 " >= 0",
             out);
    return out;
  }
  if (!(out.residual <= def.accept_residual)) {
    out.status = CareStatus::NotStabilizing;
    out.message = "the relative CARE residual " + std::to_string(out.residual) + " exceeds " +
                  std::to_string(def.accept_residual);
    return out;
  }
  out.status = CareStatus::Ok;
  return out;
}

}  // namespace pushsim::control
