#pragma once
// The discrete-time algebraic Riccati equation of the infinite-horizon discrete LQR
//     P = A^T P A - A^T P B (R + B^T P B)^-1 B^T P A + Q,     K = (R + B^T P B)^-1 B^T P A,
// for x_{k+1} = A x_k + B u_k, u_k = -K x_k, minimising sum_k x_k^T Q x_k + u_k^T R u_k.
// The stabilizing solution P (every eigenvalue of A - B K strictly inside the unit circle)
// exists and is unique when (A, B) is stabilizable and (A, Q) is detectable. The ZMP preview
// controller (control/walking/zmp_preview.hpp) designs its gains with it.
//
// Method (no external solver; small dense systems):
// 1. The structure-preserving doubling algorithm (SDA, Chu, Fan and Lin 2005). With
//    G = B R^-1 B^T and the iterates A_0 = A, G_0 = G, H_0 = Q, W_k = I + G_k H_k:
//        A_{k+1} = A_k W_k^-1 A_k
//        G_{k+1} = G_k + A_k W_k^-1 G_k A_k^T
//        H_{k+1} = H_k + A_k^T H_k W_k^-1 A_k
//    H_k equals the Riccati difference iterate P_{2^k} started from P_0 = 0, so it rises
//    monotonically to P, and the error falls like rho(A - B K)^(2^(k+1)): a closed loop whose
//    slowest pole sits at 0.999 converges in about 15 steps where value iteration would need
//    tens of thousands. W_k is never singular (G_k, H_k >= 0 makes every eigenvalue of G_k H_k
//    real and >= 0), and A need not be invertible.
// 2. Newton (Hewer 1971) refinement in defect-correction form: with K and A_c = A - B K from
//    the current P and the residual F(P) = Q + A^T P A - A^T P B S^-1 B^T P A - P, the
//    correction E of the Stein equation E = A_c^T E A_c + F(P) gives F(P + E) of second
//    order in E. It runs only while the residual is above rounding level, and a step is kept
//    only if it lowers the residual.
// 3. The result is checked, not trusted: the relative residual is reported, and the spectral
//    radius of A - B K must be below 1.
// Failures are data. Malformed input (sizes, non-finite entries, Q not symmetric positive
// semidefinite, R not symmetric positive definite) is a caller's bug and throws.
#include <Eigen/Core>
#include <string>

namespace pushsim::control {

enum class DareStatus {
  Ok,
  NotStabilizable,  // a mode with |lambda| >= 1 is uncontrollable from B: no stabilizing P
  NotDetectable,    // a mode with |lambda| >= 1 is unseen by Q (doubling needs detectability)
  NotConverged,     // the doubling did not settle in max_iterations, or overflowed
  NotStabilizing,   // the computed P leaves rho(A - B K) >= 1, or its residual is too large
};

const char* toString(DareStatus status);

struct DareDef {
  int max_iterations = 60;           // doubling steps (step k reaches the horizon 2^k)
  // relative change ||H_{k+1} - H_k||_F / ||H_{k+1}||_F that ends step 1
  double tolerance = 1e-15;
  int max_newton_iterations = 4;     // step 2
  double residual_tolerance = 1e-15; // relative residual below which step 2 is skipped
  double accept_residual = 1e-9;     // largest relative residual reported as Ok
  double symmetry_tolerance = 1e-12; // ||Q - Q^T||_F (and R's) may be this * ||Q||_F
  double psd_tolerance = 1e-12;      // Q's smallest eigenvalue may be -this * ||Q||_F
};

struct DareResult {
  DareStatus status = DareStatus::NotConverged;
  std::string message;          // what failed, for humans; empty when Ok
  Eigen::MatrixXd P;            // n x n symmetric stabilizing solution (valid when Ok)
  Eigen::MatrixXd K;            // m x n gain (R + B^T P B)^-1 B^T P A (valid when Ok)
  // ||F(P)||_F / (||Q||_F + ||A^T P A||_F + ||A^T P B S^-1 B^T P A||_F + ||P||_F): 0 for an
  // exact solution, about 1e-16 at rounding level
  double residual = 0.0;
  double residual_abs = 0.0;    // ||F(P)||_F
  Eigen::VectorXcd closed_loop_eigenvalues;  // eigenvalues of A - B K
  double spectral_radius = 0.0;              // their largest modulus (< 1 when Ok)
  int iterations = 0;           // doubling steps
  int newton_iterations = 0;    // refinement steps taken
};

/// Solves the DARE for the n-state, m-input system (A, B) with costs Q (n x n), R (m x m).
/// Never throws on numerical trouble; check `status`.
/// @throws std::invalid_argument if the sizes disagree (n, m > 0), an entry is not finite, Q
///   is not symmetric positive semidefinite, R is not symmetric positive definite, or `def`
///   has a non-positive iteration count or tolerance.
DareResult solveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const DareDef& def = {});

}  // namespace pushsim::control
