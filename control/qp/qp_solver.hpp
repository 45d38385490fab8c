#pragma once
// Goldfarb-Idnani dual active-set solver for dense strictly convex QPs
// (D. Goldfarb, A. Idnani, "A numerically stable dual method for solving strictly convex
// quadratic programs", Math. Programming 27, 1983).
//
// The method, as implemented here:
//  - Start at the unconstrained minimum x = -H^-1 g, which is dual feasible (no active
//    rows, no multipliers). With H = L L' keep J = L^-T Q and an upper-triangular R such
//    that L^-1 N = Q [R; 0], N being the normals of the q active rows. J1 = J(:, 0:q),
//    J2 = J(:, q:n).
//  - Add every equality row first (its multiplier has no sign, so the full step is always
//    taken; a row dependent on earlier ones is redundant if consistent, else infeasible).
//  - Dual loop: pick the most violated inequality/bound p (slack scaled by its row norm).
//    With d = J' n_p, the primal step direction is z = J2 d2 and the change of the active
//    multipliers is r = R^-1 d1. The full step t2 = -s_p / (z' n_p) makes p active; the
//    partial step t1 = min over active inequalities with r_j > 0 of u_j / r_j keeps the
//    multipliers non-negative. Take t = min(t1, t2): on t2 add p, on t1 drop the blocking
//    row and retry p. z = 0 and no blocking row means p cannot be satisfied: infeasible.
//  - Adding and dropping rows update J and R with Givens rotations, O(n^2) each, so a
//    normal linearly dependent on the active ones is detected (d2 = 0) rather than
//    factorized; degenerate and duplicate rows are handled by the same rule.
// Every iterate is the minimum over its active set with non-negative multipliers, so the
// first primal-feasible iterate is the optimum.
//
// Warm start: the ids of a previous active set are first made active without a step (the
// dependent or redundant ones skipped), x and the multipliers are recomputed for that set,
// and rows with negative multipliers are dropped, most negative first, until the point is
// dual feasible. The dual loop then starts from there; an unchanged active set costs no
// iteration at all.
//
// Memory: a QpWorkspace is sized once for maximal dimensions; solveQp() never allocates.
#include <span>

#include <Eigen/Core>

#include "control/qp/qp_problem.hpp"

namespace pushsim::control {

/// Scratch memory for solveQp(), valid for every problem no larger than its capacity.
/// Its contents are internal; one workspace must not be shared by concurrent solves.
struct QpWorkspace {
  QpDims capacity;
  Eigen::MatrixXd L;        // Cholesky factor U = L' of H = U' U (upper triangle used)
  Eigen::MatrixXd J;        // L^-T Q
  Eigen::MatrixXd R;        // upper-triangular factor of the active normals
  Eigen::MatrixXd AT;       // A_eq' (columns are normals)
  Eigen::MatrixXd CT;       // C_in' (columns are normals)
  Eigen::VectorXd a_norm;   // row norms of A_eq (rows are used normalized)
  Eigen::VectorXd c_norm;   // row norms of C_in (rows are used normalized)
  Eigen::VectorXd s_in;     // inequality slacks C_in x - d_in
  Eigen::VectorXd np;       // normal of the row being added
  Eigen::VectorXd d;        // J' np
  Eigen::VectorXd z;        // primal step direction
  Eigen::VectorXd r;        // active multiplier change
  Eigen::VectorXd u;        // active multipliers
  Eigen::VectorXd tmp;      // general scratch (size n)
  Eigen::VectorXd tmp2;     // general scratch (size n)
  Eigen::VectorXi active;   // active constraint ids, positions 0 .. q-1
  Eigen::VectorXi warm;     // copy of the warm-start ids
  Eigen::VectorXi is_active;  // per constraint id: 1 if active
};

/// @throws std::invalid_argument if max_dims.n < 1 or a size is negative.
QpWorkspace makeQpWorkspace(const QpDims& max_dims);

/// The factor the dual method starts from, for reuse: H = U' U with U upper triangular, and
/// J0 = U^-1 (upper triangular). factorQpHessian() is the O(n^3) part of every solveQp() (its
/// dot-product reductions do not vectorize), so a caller whose H is unchanged between solves,
/// or who knows a cheaper way to the factor (e.g. a block-diagonal H, factor by block), can pass
/// it to solveQpFactored() instead. The results are the same bit for bit as solveQp()'s.
struct QpHessianFactor {
  int n = 0;                       // size of the factored H
  bool positive_definite = false;  // false: the last factorization found H not PD
  Eigen::MatrixXd U;               // n x n, upper triangle valid
  Eigen::MatrixXd J0;              // n x n, U^-1, upper triangle valid
};

/// A factor with room for an n x n H. @throws std::invalid_argument if n < 1.
QpHessianFactor makeQpHessianFactor(int n);

/// Factorizes H (its upper triangle is read) exactly as solveQp() does; pivots below
/// settings.pd_tol * max(diag H) leave positive_definite false. Never allocates.
/// @pre factor.U and factor.J0 are at least H.rows() square (checked: returns false).
/// @returns factor.positive_definite.
bool factorQpHessian(const Eigen::Ref<const Eigen::MatrixXd>& H, const QpSettings& settings,
                     QpHessianFactor& factor);

/// Solves `problem` into `result`. Never throws, never prints, never allocates.
/// @param warm_active constraint ids of a previous active set (e.g.
///   result.active.head(result.n_active) of the last solve; it may alias `result`).
///   Ids of equalities and infinite bounds are ignored.
/// @pre result was made by makeQpResult(dimsOf(problem)) (checked: InvalidInput "result").
/// @pre dimsOf(problem) fits workspace.capacity (checked: InvalidInput "workspace").
/// On InvalidInput and NotPositiveDefinite x and multipliers are zero; on Infeasible and
/// MaxIterations they hold the last iterate.
void solveQp(const QpProblem& problem, const QpSettings& settings, QpWorkspace& workspace,
             QpResult& result, std::span<const int> warm_active = {});

/// solveQp() with the factor of problem.H given instead of computed. Never throws, never
/// prints, never allocates.
/// @pre factor was computed from problem.H (not checked beyond its size: a factor of another H
///   gives a wrong answer); factor.n == n (checked: InvalidInput "factor"). A factor with
///   positive_definite false reports NotPositiveDefinite.
void solveQpFactored(const QpProblem& problem, const QpHessianFactor& factor,
                     const QpSettings& settings, QpWorkspace& workspace, QpResult& result,
                     std::span<const int> warm_active = {});

}  // namespace pushsim::control
