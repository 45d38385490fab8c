#pragma once
// Popov-Belevitch-Hautus (PBH) tests of the modes of a linear system x' = A x + B u:
// a mode (eigenvalue lambda of A) is uncontrollable when [A - lambda I, B] loses rank.
// (A, B) is stabilizable when no mode with Re(lambda) >= 0 is uncontrollable, and (A, C) is
// detectable when (A^T, C^T) is stabilizable; for a cost x^T Q x with Q = C^T C >= 0 the
// rank of [A^T - lambda I, Q] is that of [A^T - lambda I, C^T], so Q can stand in for C^T.
// These are the diagnostics of the CARE solver (care.hpp) when it finds no stabilizing
// solution; they cost one eigenvalue decomposition and one complex SVD per tested mode.
// For a discrete-time system x+ = A x + B u the same rank test applies to the modes with
// |lambda| >= 1 instead (the diagnostics of the DARE solver, dare.hpp).
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace pushsim::control {

struct PbhDef {
  // a mode counts as not strictly stable when Re(lambda) >= -axis_tolerance * (1 + ||A||_F)
  // (continuous time), or when |lambda| >= 1 - axis_tolerance (discrete time)
  double axis_tolerance = 1e-9;
  // [A - lambda I, B] counts as rank deficient when its smallest singular value is below
  // rank_tolerance * (||A||_F + ||B||_F + |lambda|)
  double rank_tolerance = 1e-9;
};

struct PbhMode {
  std::complex<double> eigenvalue;
  double sigma_min = 0.0;  // smallest singular value of [A - lambda I, B], relative (see PbhDef)
};

/// The modes of A with Re(lambda) >= 0 (see PbhDef) that B cannot move, i.e. the reasons
/// (A, B) is not stabilizable. Empty: (A, B) is stabilizable.
/// @throws std::invalid_argument on inconsistent sizes.
std::vector<PbhMode> unstabilizableModes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const PbhDef& def = {});

/// The same for the discrete-time system x+ = A x + B u: the modes with |lambda| >= 1 (see
/// PbhDef) that B cannot move. Empty: (A, B) is stabilizable in discrete time.
/// @throws std::invalid_argument on inconsistent sizes.
std::vector<PbhMode> unstabilizableModesDiscrete(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                 const PbhDef& def = {});

}  // namespace pushsim::control
