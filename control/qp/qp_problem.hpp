#pragma once
// The data of a dense convex QP, its solver settings and its result, as plain structs.
//
//   minimize    1/2 x' H x + g' x
//   subject to  A_eq x  = b_eq          (n_eq rows)
//               C_in x >= d_in          (n_in rows; write a <= row as -c' x >= -d)
//               lb <= x <= ub           (per variable; +-infinity switches a side off)
//
// H must be symmetric positive definite (the Goldfarb-Idnani method needs a strictly convex
// objective). All matrices are dense and column-major (Eigen defaults).
#include <Eigen/Core>

namespace pushsim::control {

/// Problem data. Build it with makeQpProblem(), then overwrite the values in place each
/// solve: the sizes fixed at creation are what the workspace and result are built for.
struct QpProblem {
  Eigen::MatrixXd H;     // n x n Hessian, symmetric positive definite
  Eigen::VectorXd g;     // n linear cost
  Eigen::MatrixXd A_eq;  // n_eq x n equality rows
  Eigen::VectorXd b_eq;  // n_eq
  Eigen::MatrixXd C_in;  // n_in x n inequality rows, C_in x >= d_in
  Eigen::VectorXd d_in;  // n_in
  Eigen::VectorXd lb;    // n lower bounds, -infinity = none
  Eigen::VectorXd ub;    // n upper bounds, +infinity = none
};

/// Sizes of a problem (or the capacity of a workspace).
struct QpDims {
  int n = 0;     // variables
  int n_eq = 0;  // equality rows
  int n_in = 0;  // general inequality rows (bounds not counted)
};

/// A zero problem of the given sizes with H = identity and all bounds infinite.
/// @throws std::invalid_argument if n < 1 or n_eq, n_in < 0.
QpProblem makeQpProblem(const QpDims& dims);

/// The sizes read from the matrices of `problem` (n from g).
QpDims dimsOf(const QpProblem& problem);

/// One numbering for every constraint, used by the active set and by warm starts:
///   [0, n_eq)                         equality row i        id = i
///   [n_eq, n_eq + n_in)               inequality row j      id = n_eq + j
///   [n_eq + n_in, n_eq + n_in + n)    lower bound of x_k    id = n_eq + n_in + k
///   [n_eq + n_in + n, ... + 2 n)      upper bound of x_k    id = n_eq + n_in + n + k
enum class QpConstraintKind { Equality, Inequality, LowerBound, UpperBound };

struct QpConstraintRef {
  QpConstraintKind kind = QpConstraintKind::Equality;
  int index = 0;  // row (equality / inequality) or variable (bounds)
};

/// Total number of constraint ids: n_eq + n_in + 2 n.
int constraintCount(const QpDims& dims);
int equalityId(const QpDims& dims, int row);
int inequalityId(const QpDims& dims, int row);
int lowerBoundId(const QpDims& dims, int variable);
int upperBoundId(const QpDims& dims, int variable);
/// @pre 0 <= id < constraintCount(dims)
QpConstraintRef decodeConstraintId(const QpDims& dims, int id);

/// Solver settings, with defaults that suit problems scaled to O(1..1e3).
struct QpSettings {
  // active-set changes (additions + removals) allowed in the dual loop; 0 selects
  // 10 * (n + n_eq + n_in + 2 n)
  int max_iterations = 0;
  // a row is violated when its slack, divided by the row norm, is below
  // -feasibility_tol * (1 + max|x_i|); also the test for redundant equality rows
  double feasibility_tol = 1e-9;
  // a new row counts as linearly dependent on the active rows when the part of its
  // normal outside their span is below dependency_tol of the whole (H^-1 metric)
  double dependency_tol = 1e-10;
  // Cholesky pivots below pd_tol * max(diag H) report NotPositiveDefinite
  double pd_tol = 1e-13;
  // relative asymmetry |H_ij - H_ji| <= symmetry_tol * (1 + max|H|) accepted
  double symmetry_tol = 1e-9;
};

QpSettings defaultQpSettings();

/// @throws std::invalid_argument naming the field if a tolerance is not finite and > 0 or
///   max_iterations < 0.
void validateQpSettings(const QpSettings& settings);

enum class QpStatus {
  Optimal,              // KKT point found (unique, since H is positive definite)
  Infeasible,           // the constraints have no common point (or equalities conflict)
  NotPositiveDefinite,  // H is not (numerically) positive definite: not strictly convex
  MaxIterations,        // iteration budget spent; x is the last (infeasible) dual iterate
  InvalidInput,         // NaN/inf data, wrong sizes, asymmetric H, bad warm start id
};

/// "optimal", "infeasible", ... (static strings).
const char* toString(QpStatus status);

/// Outcome of a solve. Sized once with makeQpResult() for a problem shape.
/// Multiplier signs: at the solution
///   H x + g = A_eq' y_eq + C_in' y_in + y_bnd,
///   y_in >= 0, y_bnd_k >= 0 when x_k sits on lb_k, y_bnd_k <= 0 when on ub_k.
struct QpResult {
  QpStatus status = QpStatus::InvalidInput;
  Eigen::VectorXd x;       // n primal solution
  Eigen::VectorXd y_eq;    // n_eq equality multipliers
  Eigen::VectorXd y_in;    // n_in inequality multipliers
  Eigen::VectorXd y_bnd;   // n bound multipliers (signed, see above)
  Eigen::VectorXi active;  // capacity n; active(0 .. n_active-1) are constraint ids
  int n_active = 0;
  int iterations = 0;       // active-set changes in the dual loop (warm-start rows not counted)
  int warm_rows_kept = 0;   // warm-start rows that survived into the first dual iteration
  double objective = 0.0;   // 1/2 x'Hx + g'x at x
  const char* invalid_field = nullptr;  // on InvalidInput: which field (static string)
};

/// @throws std::invalid_argument on negative sizes or n < 1.
QpResult makeQpResult(const QpDims& dims);

}  // namespace pushsim::control
