#pragma once
// The continuous-time algebraic Riccati equation of the infinite-horizon LQR (thesis eq. 3.19):
//     A^T S + S A - S B R^-1 B^T S + Q = 0,    K = R^-1 B^T S,    u = -K x,
// whose stabilizing solution S (A - B K has every eigenvalue in the open left half plane)
// minimises the cost integral of x^T Q x + u^T R u.
//
// Method (no external solver):
// 1. The Hamiltonian H = [A, -G; -Q, -A^T], G = B R^-1 B^T, has the stable invariant
//    subspace span [I; S]. Its matrix sign function W = sign(H) (Newton iteration
//    W <- (W / c + c W^-1) / 2 with the determinant scaling c = |det W|^(1/2n) of Byers 1987,
//    switched off near convergence) satisfies (W + I) [I; S] = 0, so S is the least-squares
//    solution of [W12; W22 + I] S = -[W11 + I; W21] (Roberts 1980).
// 2. Newton (Kleinman) refinement in defect-correction form: with K = R^-1 B^T S,
//    A_c = A - B K and the residual Res(S), the correction E of
//        A_c^T E + E A_c + Res(S) = 0            (lyapunov.hpp)
//    gives Res(S + E) = -E G E, so the residual falls quadratically to rounding level.
// 3. The result is checked, not trusted: the relative residual is reported, and every
//    eigenvalue of A - B K must have a negative real part.
// Failures are data: R not positive definite, Q not positive semidefinite, a mode with
// Re >= 0 that B cannot move (not stabilizable) or that Q does not see (not detectable; then
// no stabilizing solution exists), found with the PBH tests of controllability.hpp.
#include <Eigen/Core>
#include <string>

namespace pushsim::control {

enum class CareStatus {
  Ok,
  BadSize,                   // inconsistent matrix sizes, or non-finite entries
  RNotPositiveDefinite,      // R not symmetric positive definite
  QNotPositiveSemidefinite,  // Q not symmetric positive semidefinite
  NotStabilizable,           // a mode with Re >= 0 is uncontrollable from B
  NotDetectable,             // a mode with Re >= 0 is unobservable in Q
  NoConvergence,             // the Hamiltonian has eigenvalues (near) the imaginary axis
  NotStabilizing,            // the computed S does not stabilise A - B K or its residual is large
};

const char* toString(CareStatus status);

struct CareDef {
  double sign_tolerance = 1e-10;      // relative change of the sign iterate that ends step 1
  int max_sign_iterations = 100;
  int max_newton_iterations = 8;      // step 2
  double residual_tolerance = 1e-14;  // relative residual that ends step 2 early
  double accept_residual = 1e-8;      // largest relative residual reported as Ok
  double psd_tolerance = 1e-10;       // Q's smallest eigenvalue may be -this * ||Q||_F
};

struct CareResult {
  CareStatus status = CareStatus::BadSize;
  std::string message;          // what failed, for humans; empty when Ok
  Eigen::MatrixXd S;            // n x n symmetric stabilizing solution (valid when Ok)
  Eigen::MatrixXd K;            // m x n gain R^-1 B^T S (valid when Ok)
  // ||Res(S)||_F / (||Q||_F + ||A^T S + S A||_F + ||S G S||_F): 0 for an exact solution
  double residual = 0.0;
  double residual_abs = 0.0;    // ||Res(S)||_F
  Eigen::VectorXcd closed_loop_eigenvalues;  // eigenvalues of A - B K
  double max_real_eigenvalue = 0.0;          // largest real part among them (< 0 when Ok)
  int sign_iterations = 0;
  int newton_iterations = 0;
};

/// Solves the CARE for the n-state, m-input system (A, B) with costs Q (n x n), R (m x m).
/// Never throws on numerical trouble; check `status`.
CareResult solveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const CareDef& def = {});

}  // namespace pushsim::control
