#include "control/lqr/dare.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "control/lqr/controllability.hpp"

namespace pushsim::control {
namespace {

std::string complexText(std::complex<double> z) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g%+.6gi", z.real(), z.imag());
  return buf;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

Eigen::MatrixXd symmetric(const Eigen::MatrixXd& M) { return 0.5 * (M + M.transpose()); }

// F(P), the gain and the relative size of F (see DareResult::residual)
struct Residual {
  Eigen::MatrixXd F;
  Eigen::MatrixXd K;
  double abs = std::numeric_limits<double>::infinity();
  double rel = std::numeric_limits<double>::infinity();
};

Residual dareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R, const Eigen::MatrixXd& P) {
  Residual r;
  const Eigen::MatrixXd PA = P * A;
  const Eigen::MatrixXd S = symmetric(R + B.transpose() * P * B);
  const Eigen::MatrixXd BtPA = B.transpose() * PA;  // m x n
  // S = R + B^T P B > 0 whenever P >= 0; an iterate that is not PSD falls back to LU
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  r.K = llt.info() == Eigen::Success ? Eigen::MatrixXd(llt.solve(BtPA))
                                     : Eigen::MatrixXd(S.partialPivLu().solve(BtPA));
  const Eigen::MatrixXd AtPA = A.transpose() * PA;
  const Eigen::MatrixXd quad = BtPA.transpose() * r.K;
  r.F = symmetric(Q + AtPA - quad - P);
  if (!r.F.allFinite()) return r;
  r.abs = r.F.norm();
  const double scale = Q.norm() + AtPA.norm() + quad.norm() + P.norm();
  r.rel = scale > 0.0 ? r.abs / scale : r.abs;
  return r;
}

// X = Ac^T X Ac + F for rho(Ac) < 1 by Smith's doubling: X = sum_k (Ac^T)^k F Ac^k, summed
// 2^j terms at a time; false if it does not settle (Ac not stable)
bool solveStein(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& F, Eigen::MatrixXd& X) {
  X = F;
  Eigen::MatrixXd M = Ac;
  for (int it = 0; it < 64; ++it) {
    const Eigen::MatrixXd term = M.transpose() * X * M;
    X += term;
    if (!X.allFinite()) return false;
    if (term.norm() <= 1e-17 * X.norm()) {
      X = symmetric(X);
      return true;
    }
    M = M * M;
  }
  return false;
}

// why no stabilizing solution was found: the discrete PBH tests on (A, B) and on (A^T, Q)
void diagnose(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
              DareStatus fallback, const std::string& what, DareResult& out) {
  const PbhDef pbh;
  const std::vector<PbhMode> unstab = unstabilizableModesDiscrete(A, B, pbh);
  if (!unstab.empty()) {
    out.status = DareStatus::NotStabilizable;
    out.message = "(A, B) is not stabilizable: " + std::to_string(unstab.size()) +
                  " mode(s) with |lambda| >= 1 cannot be moved by the inputs, e.g. lambda = " +
                  complexText(unstab.front().eigenvalue) + " (PBH relative sigma_min " +
                  number(unstab.front().sigma_min) + ")";
    return;
  }
  const std::vector<PbhMode> undet = unstabilizableModesDiscrete(A.transpose(), Q, pbh);
  if (!undet.empty()) {
    out.status = DareStatus::NotDetectable;
    out.message = "(A, Q) is not detectable: the mode lambda = " +
                  complexText(undet.front().eigenvalue) +
                  " with |lambda| >= 1 has no cost, so the doubling finds no stabilizing solution";
    return;
  }
  out.status = fallback;
  out.message = what;
}

void checkInput(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                const Eigen::MatrixXd& R, const DareDef& def) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  if (n == 0 || m == 0 || A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n ||
      R.rows() != m || R.cols() != m) {
    throw std::invalid_argument(
        "solveDare: expected A n x n, B n x m, Q n x n, R m x m with n, m > 0; got A " +
        std::to_string(A.rows()) + " x " + std::to_string(A.cols()) + ", B " +
        std::to_string(B.rows()) + " x " + std::to_string(B.cols()) + ", Q " +
        std::to_string(Q.rows()) + " x " + std::to_string(Q.cols()) + ", R " +
        std::to_string(R.rows()) + " x " + std::to_string(R.cols()));
  }
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    throw std::invalid_argument("solveDare: A, B, Q and R must be finite");
  }
  if (!(def.max_iterations > 0) || !(def.max_newton_iterations >= 0) || !(def.tolerance > 0.0) ||
      !(def.accept_residual > 0.0) || !(def.symmetry_tolerance >= 0.0) ||
      !(def.psd_tolerance >= 0.0)) {
    throw std::invalid_argument("solveDare: DareDef needs max_iterations > 0, "
                                "max_newton_iterations >= 0 and positive tolerances");
  }
  if ((R - R.transpose()).norm() > def.symmetry_tolerance * R.norm()) {
    throw std::invalid_argument("solveDare: R is not symmetric");
  }
  const Eigen::LLT<Eigen::MatrixXd> r_llt(R);
  if (r_llt.info() != Eigen::Success ||
      !(r_llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0.0)) {
    throw std::invalid_argument("solveDare: R is not positive definite");
  }
  if ((Q - Q.transpose()).norm() > def.symmetry_tolerance * Q.norm()) {
    throw std::invalid_argument("solveDare: Q is not symmetric");
  }
  const double q_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q, Eigen::EigenvaluesOnly)
                           .eigenvalues()
                           .minCoeff();
  if (q_min < -def.psd_tolerance * Q.norm()) {
    throw std::invalid_argument("solveDare: Q is not positive semidefinite (eigenvalue " +
                                number(q_min) + ")");
  }
}

}  // namespace

const char* toString(DareStatus status) {
  switch (status) {
    case DareStatus::Ok: return "ok";
    case DareStatus::NotStabilizable: return "not_stabilizable";
    case DareStatus::NotDetectable: return "not_detectable";
    case DareStatus::NotConverged: return "not_converged";
    case DareStatus::NotStabilizing: return "not_stabilizing";
  }
  return "unknown";
}

DareResult solveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const DareDef& def) {
  checkInput(A, B, Q, R, def);
  const Eigen::Index n = A.rows();
  DareResult out;
  out.residual = std::numeric_limits<double>::infinity();
  out.residual_abs = out.residual;
  out.spectral_radius = out.residual;

  // 1. structure-preserving doubling
  Eigen::MatrixXd Ak = A;
  Eigen::MatrixXd Gk = symmetric(B * R.llt().solve(B.transpose()));
  Eigen::MatrixXd Hk = symmetric(Q);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd rhs(n, 2 * n);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(n);
  bool converged = false;
  double previous_change = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= def.max_iterations; ++it) {
    out.iterations = it;
    lu.compute(I + Gk * Hk);
    rhs << Ak, Gk;
    const Eigen::MatrixXd V = lu.solve(rhs);  // [W^-1 A_k, W^-1 G_k]
    const Eigen::MatrixXd H_next = symmetric(Hk + Ak.transpose() * Hk * V.leftCols(n));
    Gk = symmetric(Gk + Ak * V.rightCols(n) * Ak.transpose());
    Ak = Ak * V.leftCols(n);
    if (!H_next.allFinite() || !Gk.allFinite() || !Ak.allFinite()) break;
    const double change = (H_next - Hk).norm();
    const double size = H_next.norm();
    Hk = H_next;
    if (change <= def.tolerance * size) {
      converged = true;
      break;
    }
    // rounding level reached before the tolerance: the change no longer falls
    if (change < 1e-10 * size && change > 0.5 * previous_change) {
      converged = true;
      break;
    }
    previous_change = change;
  }
  if (!converged) {
    diagnose(A, B, Q, DareStatus::NotConverged,
             "the doubling iteration did not converge in " + std::to_string(def.max_iterations) +
                 " steps (a closed-loop pole on or near the unit circle?)",
             out);
    return out;
  }

  // 2. Newton refinement in defect-correction form
  Eigen::MatrixXd P = Hk;
  Residual res = dareResidual(A, B, Q, R, P);
  Eigen::MatrixXd E;
  for (int it = 0; it < def.max_newton_iterations && res.rel > def.residual_tolerance; ++it) {
    if (!solveStein(A - B * res.K, res.F, E)) break;
    const Eigen::MatrixXd P_next = symmetric(P + E);
    Residual res_next = dareResidual(A, B, Q, R, P_next);
    if (!(res_next.rel < res.rel)) break;  // rounding level reached
    ++out.newton_iterations;
    P = P_next;
    res = std::move(res_next);
  }

  // 3. checks
  out.P = P;
  out.K = res.K;
  out.residual = res.rel;
  out.residual_abs = res.abs;
  if (!P.allFinite() || !res.K.allFinite()) {
    diagnose(A, B, Q, DareStatus::NotConverged, "the doubling produced a non-finite P", out);
    return out;
  }
  out.closed_loop_eigenvalues =
      Eigen::EigenSolver<Eigen::MatrixXd>(A - B * out.K, false).eigenvalues();
  out.spectral_radius = out.closed_loop_eigenvalues.cwiseAbs().maxCoeff();
  if (!(out.spectral_radius < 1.0)) {
    diagnose(A, B, Q, DareStatus::NotStabilizing,
             "A - B K has the spectral radius " + number(out.spectral_radius) + " >= 1", out);
    return out;
  }
  if (!(out.residual <= def.accept_residual)) {
    out.status = DareStatus::NotStabilizing;
    out.message = "the relative DARE residual " + number(out.residual) + " exceeds " +
                  number(def.accept_residual);
    return out;
  }
  out.status = DareStatus::Ok;
  return out;
}

}  // namespace pushsim::control
