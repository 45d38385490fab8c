#pragma once
// Test helpers for the QP solver: KKT residuals, random feasible problems, and a
// brute-force solver that enumerates active sets.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "control/qp/qp_problem.hpp"

namespace pushsim::control::testing {

/// The four KKT conditions of a QpResult, each as a worst absolute residual.
struct KktResiduals {
  double stationarity = 0.0;  // max |Hx + g - A'y_eq - C'y_in - y_bnd|
  double primal = 0.0;        // max violation of equalities, inequalities and bounds
  double dual = 0.0;          // max wrong-signed multiplier
  double complementarity = 0.0;  // max |multiplier * slack|
};

inline KktResiduals kktResiduals(const QpProblem& p, const QpResult& r) {
  KktResiduals k;
  const Eigen::VectorXd& x = r.x;
  Eigen::VectorXd stat = p.H * x + p.g - r.y_bnd;
  if (p.b_eq.size() > 0) stat -= p.A_eq.transpose() * r.y_eq;
  if (p.d_in.size() > 0) stat -= p.C_in.transpose() * r.y_in;
  k.stationarity = stat.lpNorm<Eigen::Infinity>();
  if (p.b_eq.size() > 0) {
    k.primal = std::max(k.primal, (p.A_eq * x - p.b_eq).lpNorm<Eigen::Infinity>());
  }
  for (int j = 0; j < p.d_in.size(); ++j) {
    const double s = p.C_in.row(j).dot(x) - p.d_in(j);
    k.primal = std::max(k.primal, -s);
    k.dual = std::max(k.dual, -r.y_in(j));
    k.complementarity = std::max(k.complementarity, std::abs(r.y_in(j) * s));
  }
  for (int i = 0; i < x.size(); ++i) {
    const double sl = x(i) - p.lb(i);
    const double su = p.ub(i) - x(i);
    k.primal = std::max({k.primal, -sl, -su});
    const double y = r.y_bnd(i);
    // y > 0 must sit on the lower bound, y < 0 on the upper bound
    if (y > 0.0) {
      k.complementarity = std::max(k.complementarity, std::isfinite(sl) ? y * sl : y);
    } else if (y < 0.0) {
      k.complementarity = std::max(k.complementarity, std::isfinite(su) ? -y * su : -y);
    }
  }
  return k;
}

/// A random strictly convex problem whose constraints all hold at a random point x0;
/// about a third of the inequalities and bounds pass exactly through x0.
inline QpProblem randomFeasibleProblem(std::mt19937_64& rng, const QpDims& dims,
                                       double cond = 1e3) {
  std::normal_distribution<double> N01(0.0, 1.0);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  QpProblem p = makeQpProblem(dims);
  const int n = dims.n;
  // H = Q diag(eig) Q' with eigenvalues log-spaced over [1, cond]
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = N01(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig(i) = std::pow(cond, U01(rng));
  p.H = Q * eig.asDiagonal() * Q.transpose();
  p.H = 0.5 * (p.H + p.H.transpose());
  for (int i = 0; i < n; ++i) p.g(i) = 10.0 * N01(rng);
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0(i) = N01(rng);
  for (int i = 0; i < dims.n_eq; ++i) {
    for (int j = 0; j < n; ++j) p.A_eq(i, j) = N01(rng);
    p.b_eq(i) = p.A_eq.row(i).dot(x0);
  }
  for (int i = 0; i < dims.n_in; ++i) {
    for (int j = 0; j < n; ++j) p.C_in(i, j) = N01(rng);
    const double margin = U01(rng) < 0.33 ? 0.0 : U01(rng);
    p.d_in(i) = p.C_in.row(i).dot(x0) - margin;
  }
  for (int i = 0; i < n; ++i) {
    if (U01(rng) < 0.5) p.lb(i) = x0(i) - (U01(rng) < 0.33 ? 0.0 : U01(rng));
    if (U01(rng) < 0.5) p.ub(i) = x0(i) + (U01(rng) < 0.33 ? 0.0 : U01(rng));
  }
  return p;
}

/// Brute force: the minimum of the equality-constrained problem for every subset of the
/// inequality and finite bound rows (as equalities), keeping the primal-feasible ones.
/// For a strictly convex problem the best of these is the optimum. Returns false when
/// no subset is feasible. Only for tiny problems (2^rows subsets).
inline bool bruteForceQp(const QpProblem& p, Eigen::VectorXd& x_best, double& f_best) {
  const int n = static_cast<int>(p.g.size());
  struct Row {
    Eigen::VectorXd a;
    double b;
  };
  std::vector<Row> rows;
  for (int j = 0; j < p.d_in.size(); ++j) rows.push_back({p.C_in.row(j).transpose(), p.d_in(j)});
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(p.lb(i))) rows.push_back({Eigen::VectorXd::Unit(n, i), p.lb(i)});
    if (std::isfinite(p.ub(i))) rows.push_back({-Eigen::VectorXd::Unit(n, i), -p.ub(i)});
  }
  const int m = static_cast<int>(rows.size());
  const int n_eq = static_cast<int>(p.b_eq.size());
  f_best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (unsigned mask = 0; mask < (1u << m); ++mask) {
    std::vector<int> set;
    for (int j = 0; j < m; ++j)
      if (mask & (1u << j)) set.push_back(j);
    const int k = n_eq + static_cast<int>(set.size());
    if (k > n) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + k);
    K.topLeftCorner(n, n) = p.H;
    rhs.head(n) = -p.g;
    for (int i = 0; i < n_eq; ++i) {
      K.block(n + i, 0, 1, n) = p.A_eq.row(i);
      K.block(0, n + i, n, 1) = p.A_eq.row(i).transpose();
      rhs(n + i) = p.b_eq(i);
    }
    for (int s = 0; s < static_cast<int>(set.size()); ++s) {
      const Row& r = rows[static_cast<std::size_t>(set[static_cast<std::size_t>(s)])];
      K.block(n + n_eq + s, 0, 1, n) = r.a.transpose();
      K.block(0, n + n_eq + s, n, 1) = r.a;
      rhs(n + n_eq + s) = r.b;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::VectorXd x = sol.head(n);
    bool feasible = true;
    for (const Row& r : rows) feasible = feasible && r.a.dot(x) - r.b >= -1e-9;
    if (!feasible) continue;
    const double f = 0.5 * x.dot(p.H * x) + p.g.dot(x);
    if (f < f_best) {
      f_best = f;
      x_best = x;
      found = true;
    }
  }
  return found;
}

}  // namespace pushsim::control::testing
