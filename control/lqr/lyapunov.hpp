#pragma once
// Continuous Lyapunov equation  A^T X + X A + C = 0  for a stable A (every eigenvalue with
// negative real part), solved with the matrix sign function (Roberts 1980).
//
// Why the sign function: the block matrix Z = [A, 0; C, -A^T] has the invariant subspace
// [I; -X] for the eigenvalues of A, and sign(Z) = [-I, 0; 2X, I]. Its Newton iteration
// Z <- (Z / c + c Z^-1) / 2 keeps the block structure, so it runs on the blocks only:
//     A <- (A / c + c A^-1) / 2,      C <- (C / c + c A^-T C A^-1) / 2,
// A -> -I and C -> 2X. The scale c = |det A|^(1/n) (Byers 1987) evens out eigenvalues of very
// different size in the first steps; it is switched off once the iterate is close, which
// restores quadratic convergence. One LU per step, real arithmetic only.
#include <Eigen/Core>

namespace pushsim::control {

struct LyapunovDef {
  double tolerance = 1e-13;  // stop when ||A_k + I||_1 falls below this (A_k -> -I)
  int max_iterations = 100;
};

struct LyapunovResult {
  bool converged = false;  // false: A is not stable (or too close to the imaginary axis)
  int iterations = 0;
  Eigen::MatrixXd X;       // n x n; symmetric when C is
  double residual = 0.0;   // ||A^T X + X A + C||_F / (2 ||A||_F ||X||_F + ||C||_F)
};

/// Solves A^T X + X A + C = 0.
/// @pre A stable; otherwise converged = false (an eigenvalue of A on or near the imaginary
///   axis makes an iterate singular; an unstable one gives a wrong X, caught by residual).
/// @throws std::invalid_argument if A is not square or C has another size.
LyapunovResult solveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                             const LyapunovDef& def = {});

}  // namespace pushsim::control
