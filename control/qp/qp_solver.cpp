#include "control/qp/qp_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pushsim::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// a multiplier change below this (rows are normalized, so r is dimensionless) is rounding
// noise and must not block a step
constexpr double kRTiny = 1e-12;

// H = U' U with U upper triangular, reading the upper triangle of H's leading n x n block;
// then J = L^-T = U^-1. Both loops run down columns, which are contiguous in memory. U and J
// may be larger than n (a workspace's capacity).
bool choleskyInverse(const Eigen::Ref<const Eigen::MatrixXd>& H, int n, double pd_tol,
                     Eigen::MatrixXd& U, Eigen::MatrixXd& J) {
  double diag_max = 0.0;
  for (int i = 0; i < n; ++i) diag_max = std::max(diag_max, H(i, i));
  if (!(diag_max > 0.0)) return false;
  const double pivot_min = pd_tol * diag_max;
  for (int j = 0; j < n; ++j) {
    const double* uj = &U(0, j);
    for (int k = 0; k < j; ++k) {
      const double* uk = &U(0, k);
      double t = H(k, j);
      for (int m = 0; m < k; ++m) t -= uk[m] * uj[m];
      U(k, j) = t / uk[k];
    }
    double s = H(j, j);
    for (int m = 0; m < j; ++m) s -= uj[m] * uj[m];
    if (!(s > pivot_min)) return false;
    U(j, j) = std::sqrt(s);
  }
  // column c of J solves U J(:, c) = e_c; back substitution in column (axpy) form
  for (int c = 0; c < n; ++c) {
    double* jc = &J(0, c);
    for (int i = 0; i < n; ++i) jc[i] = 0.0;
    jc[c] = 1.0;
    for (int k = c; k >= 0; --k) {
      const double v = jc[k] / U(k, k);
      jc[k] = v;
      const double* uk = &U(0, k);
      for (int i = 0; i < k; ++i) jc[i] -= v * uk[i];
    }
  }
  return true;
}

// the state of one solve: problem, workspace, sizes and the active count q
class GiSolve {
 public:
  GiSolve(const QpProblem& problem, const QpSettings& settings, QpWorkspace& ws,
          QpResult& result, const QpHessianFactor* factor = nullptr)
      : P_(problem), S_(settings), W_(ws), out_(result), x_(result.x), factor_(factor) {
    const QpDims dims = dimsOf(problem);
    n_ = dims.n;
    n_eq_ = dims.n_eq;
    n_in_ = dims.n_in;
    m_ = constraintCount(dims);
    dims_ = dims;
  }

  void run(std::span<const int> warm_active);

 private:
  const char* validate(std::span<const int> warm_active) const;
  bool factorHessian();
  void prepareRows();
  double loadNormal(int id);
  double rowNorm(int id) const;
  void computeStep();
  void backSubstituteR(const double* b, double* y) const;
  double d2SquaredNorm() const { return q_ < n_ ? W_.d.segment(q_, n_ - q_).squaredNorm() : 0.0; }
  bool dependent() const {
    const double dd = W_.d.head(n_).squaredNorm();
    return d2SquaredNorm() <= S_.dependency_tol * S_.dependency_tol * dd;
  }
  void addActive(int id);
  void dropActive(int k);
  void recomputePrimalDual();
  void warmStart(int n_warm);
  double xScale() const { return 1.0 + x_.head(n_).lpNorm<Eigen::Infinity>(); }
  int mostViolated();
  void finish(QpStatus status);
  void fail(QpStatus status, const char* field);

  const QpProblem& P_;
  const QpSettings& S_;
  QpWorkspace& W_;
  QpResult& out_;
  Eigen::VectorXd& x_;
  const QpHessianFactor* factor_;  // given by the caller, or null: factorize H here
  QpDims dims_;
  int n_ = 0, n_eq_ = 0, n_in_ = 0, m_ = 0;
  int q_ = 0;           // active rows
  int iterations_ = 0;  // active-set changes in the dual loop
};

bool finiteTol(double v) { return std::isfinite(v) && v > 0.0; }

// no NaN or infinity among the entries: one pass that vectorizes (Eigen's allFinite()
// evaluates x - x twice and compares, which showed as 7 % of a 68-variable MPC solve)
template <typename Dense>
bool allFinite(const Dense& m) {
  const double* p = m.data();
  const Eigen::Index size = m.size();
  bool finite = true;
  for (Eigen::Index i = 0; i < size; ++i) {
    finite &= std::abs(p[i]) <= std::numeric_limits<double>::max();
  }
  return finite;
}

const char* GiSolve::validate(std::span<const int> warm_active) const {
  if (!finiteTol(S_.feasibility_tol) || !finiteTol(S_.dependency_tol) ||
      !finiteTol(S_.pd_tol) || !finiteTol(S_.symmetry_tol) || S_.max_iterations < 0) {
    return "settings";
  }
  if (n_ < 1) return "g";
  if (P_.H.rows() != n_ || P_.H.cols() != n_) return "H";
  if (P_.A_eq.rows() != n_eq_ || (n_eq_ > 0 && P_.A_eq.cols() != n_)) return "A_eq";
  if (P_.C_in.rows() != n_in_ || (n_in_ > 0 && P_.C_in.cols() != n_)) return "C_in";
  if (P_.lb.size() != n_) return "lb";
  if (P_.ub.size() != n_) return "ub";
  if (n_ > W_.capacity.n || n_eq_ > W_.capacity.n_eq || n_in_ > W_.capacity.n_in) {
    return "workspace";
  }
  if (factor_ != nullptr &&
      (factor_->n != n_ || factor_->J0.rows() < n_ || factor_->J0.cols() < n_)) {
    return "factor";
  }
  if (out_.x.size() != n_ || out_.y_eq.size() != n_eq_ || out_.y_in.size() != n_in_ ||
      out_.y_bnd.size() != n_ || out_.active.size() < n_) {
    return "result";
  }
  if (!allFinite(P_.H)) return "H";
  if (!allFinite(P_.g)) return "g";
  if (!allFinite(P_.A_eq)) return "A_eq";
  if (!allFinite(P_.b_eq)) return "b_eq";
  if (!allFinite(P_.C_in)) return "C_in";
  if (!allFinite(P_.d_in)) return "d_in";
  for (int k = 0; k < n_; ++k) {
    // NaN, or a bound that excludes every real number, is bad data rather than infeasibility
    if (std::isnan(P_.lb(k)) || P_.lb(k) == kInf) return "lb";
    if (std::isnan(P_.ub(k)) || P_.ub(k) == -kInf) return "ub";
  }
  const double h_max = P_.H.cwiseAbs().maxCoeff();
  const double sym_tol = S_.symmetry_tol * (1.0 + h_max);
  for (int j = 0; j < n_; ++j) {
    for (int i = j + 1; i < n_; ++i) {
      if (std::abs(P_.H(i, j) - P_.H(j, i)) > sym_tol) return "H (not symmetric)";
    }
  }
  if (static_cast<int>(warm_active.size()) > n_) return "warm_active";
  for (int id : warm_active) {
    if (id < 0 || id >= m_) return "warm_active";
  }
  return nullptr;
}

// the caller's factor, copied into the workspace (the dual loop rotates J), or a new one
bool GiSolve::factorHessian() {
  if (factor_ != nullptr) {
    if (!factor_->positive_definite) return false;
    W_.J.topLeftCorner(n_, n_).triangularView<Eigen::Upper>() =
        factor_->J0.topLeftCorner(n_, n_);
    W_.J.topLeftCorner(n_, n_).triangularView<Eigen::StrictlyLower>().setZero();
    return true;
  }
  return choleskyInverse(P_.H, n_, S_.pd_tol, W_.L, W_.J);
}

// transposed, normalized copies of the general rows: normals become contiguous columns
void GiSolve::prepareRows() {
  for (int i = 0; i < n_eq_; ++i) W_.a_norm(i) = P_.A_eq.row(i).norm();
  for (int j = 0; j < n_in_; ++j) W_.c_norm(j) = P_.C_in.row(j).norm();
  if (n_eq_ > 0) W_.AT.topLeftCorner(n_, n_eq_) = P_.A_eq.transpose();
  if (n_in_ > 0) W_.CT.topLeftCorner(n_, n_in_) = P_.C_in.transpose();
}

double GiSolve::rowNorm(int id) const {
  const QpConstraintRef ref = decodeConstraintId(dims_, id);
  switch (ref.kind) {
    case QpConstraintKind::Equality: return W_.a_norm(ref.index);
    case QpConstraintKind::Inequality: return W_.c_norm(ref.index);
    default: return 1.0;
  }
}

// writes the unit normal of row `id` into np and returns its scaled right-hand side, so
// that the row reads np' x >= rhs (or = rhs)
double GiSolve::loadNormal(int id) {
  auto np = W_.np.head(n_);
  const QpConstraintRef ref = decodeConstraintId(dims_, id);
  switch (ref.kind) {
    case QpConstraintKind::Equality: {
      const double inv = 1.0 / W_.a_norm(ref.index);
      np = W_.AT.col(ref.index).head(n_) * inv;
      return P_.b_eq(ref.index) * inv;
    }
    case QpConstraintKind::Inequality: {
      const double inv = 1.0 / W_.c_norm(ref.index);
      np = W_.CT.col(ref.index).head(n_) * inv;
      return P_.d_in(ref.index) * inv;
    }
    case QpConstraintKind::LowerBound:
      np.setZero();
      np(ref.index) = 1.0;
      return P_.lb(ref.index);
    case QpConstraintKind::UpperBound:
      np.setZero();
      np(ref.index) = -1.0;
      return -P_.ub(ref.index);
  }
  return 0.0;
}

// d = J' np, z = J2 d2 (primal direction), r = R^-1 d1 (active multiplier change)
void GiSolve::computeStep() {
  const auto J = W_.J.topLeftCorner(n_, n_);
  W_.d.head(n_).noalias() = J.transpose() * W_.np.head(n_);
  if (q_ < n_) {
    W_.z.head(n_).noalias() = J.rightCols(n_ - q_) * W_.d.segment(q_, n_ - q_);
  } else {
    W_.z.head(n_).setZero();
  }
  backSubstituteR(W_.d.data(), W_.r.data());
}

// y = R^-1 b for the active q x q block of R, in column (axpy) form; b and y may alias
void GiSolve::backSubstituteR(const double* b, double* y) const {
  for (int i = 0; i < q_; ++i) y[i] = b[i];
  for (int k = q_ - 1; k >= 0; --k) {
    const double* rk = &W_.R(0, k);
    const double v = y[k] / rk[k];
    y[k] = v;
    for (int i = 0; i < k; ++i) y[i] -= v * rk[i];
  }
}

// makes row `id` (normal in np, d = J' np current) active at position q; the caller has
// stored its multiplier in u(q). Givens rotations fold d(q:n) into d(q).
void GiSolve::addActive(int id) {
  Eigen::MatrixXd& J = W_.J;
  Eigen::VectorXd& d = W_.d;
  for (int j = n_ - 1; j > q_; --j) {
    const double a = d(j - 1);
    const double b = d(j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);  // a, b are O(|J n|): no overflow
    const double c = a / h;
    const double s = b / h;
    d(j - 1) = h;
    d(j) = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double ja = J(i, j - 1);
      const double jb = J(i, j);
      J(i, j - 1) = c * ja + s * jb;
      J(i, j) = -s * ja + c * jb;
    }
  }
  for (int i = 0; i <= q_; ++i) W_.R(i, q_) = d(i);
  W_.active(q_) = id;
  W_.is_active(id) = 1;
  ++q_;
}

// removes the row at active position k; the Hessenberg R left behind is re-triangularized
// by rotations of rows (j, j+1), mirrored on columns (j, j+1) of J
void GiSolve::dropActive(int k) {
  Eigen::MatrixXd& J = W_.J;
  Eigen::MatrixXd& R = W_.R;
  W_.is_active(W_.active(k)) = 0;
  for (int j = k; j < q_ - 1; ++j) {
    for (int i = 0; i <= j + 1; ++i) R(i, j) = R(i, j + 1);
    W_.active(j) = W_.active(j + 1);
    W_.u(j) = W_.u(j + 1);
  }
  for (int j = k; j < q_ - 1; ++j) {
    const double a = R(j, j);
    const double b = R(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);  // a, b are O(|J n|): no overflow
    const double c = a / h;
    const double s = b / h;
    R(j, j) = h;
    R(j + 1, j) = 0.0;
    for (int l = j + 1; l < q_ - 1; ++l) {
      const double ra = R(j, l);
      const double rb = R(j + 1, l);
      R(j, l) = c * ra + s * rb;
      R(j + 1, l) = -s * ra + c * rb;
    }
    for (int i = 0; i < n_; ++i) {
      const double ja = J(i, j);
      const double jb = J(i, j + 1);
      J(i, j) = c * ja + s * jb;
      J(i, j + 1) = -s * ja + c * jb;
    }
  }
  --q_;
}

// minimum over the current active set as equalities, and its multipliers:
// a = R^-T b_A, x = J1 a - J2 J2' g, u = R^-1 (a + J1' g)
void GiSolve::recomputePrimalDual() {
  const auto J = W_.J.topLeftCorner(n_, n_);
  Eigen::VectorXd& a = W_.tmp;
  for (int i = 0; i < q_; ++i) {
    double t = loadNormal(W_.active(i));
    for (int k = 0; k < i; ++k) t -= W_.R(k, i) * a(k);
    a(i) = t / W_.R(i, i);
  }
  Eigen::VectorXd& coef = W_.tmp2;
  coef.head(q_) = a.head(q_);
  if (q_ < n_) {
    // (a negated product would be evaluated into a heap temporary: negate in place)
    coef.segment(q_, n_ - q_).noalias() = J.rightCols(n_ - q_).transpose() * P_.g;
    coef.segment(q_, n_ - q_) *= -1.0;
  }
  x_.noalias() = J * coef.head(n_);
  if (q_ > 0) {
    a.head(q_).noalias() += J.leftCols(q_).transpose() * P_.g;
    backSubstituteR(a.data(), W_.u.data());
  }
}

void GiSolve::warmStart(int n_warm) {
  int added = 0;
  for (int w = 0; w < n_warm; ++w) {
    const int id = W_.warm(w);
    if (id < n_eq_ || W_.is_active(id)) continue;
    const QpConstraintRef ref = decodeConstraintId(dims_, id);
    if (ref.kind == QpConstraintKind::Inequality && W_.c_norm(ref.index) == 0.0) continue;
    if (ref.kind == QpConstraintKind::LowerBound && !std::isfinite(P_.lb(ref.index))) continue;
    if (ref.kind == QpConstraintKind::UpperBound && !std::isfinite(P_.ub(ref.index))) continue;
    loadNormal(id);
    // no step is taken here: d = J' np decides dependence and feeds addActive; the step
    // direction z and the multiplier change r are not needed
    W_.d.head(n_).noalias() = W_.J.topLeftCorner(n_, n_).transpose() * W_.np.head(n_);
    if (dependent()) continue;
    W_.u(q_) = 0.0;
    addActive(id);
    ++added;
  }
  if (added == 0) return;
  // drop rows whose multiplier came out negative, most negative first, until the point is
  // dual feasible (the invariant the dual loop needs)
  for (;;) {
    recomputePrimalDual();
    int k_min = -1;
    double u_min = 0.0;
    for (int j = 0; j < q_; ++j) {
      if (W_.active(j) >= n_eq_ && W_.u(j) < u_min) {
        u_min = W_.u(j);
        k_min = j;
      }
    }
    if (k_min < 0) break;
    dropActive(k_min);
  }
  for (int j = 0; j < q_; ++j) {
    if (W_.active(j) >= n_eq_) ++out_.warm_rows_kept;
  }
}

// the inactive inequality or bound with the most negative normalized slack below the
// tolerance, or -1 if x is feasible
int GiSolve::mostViolated() {
  const double threshold = -S_.feasibility_tol * xScale();
  double worst = threshold;
  int p = -1;
  if (n_in_ > 0) {
    W_.s_in.head(n_in_).noalias() = P_.C_in * x_;
    W_.s_in.head(n_in_) -= P_.d_in;
    for (int j = 0; j < n_in_; ++j) {
      const double norm = W_.c_norm(j);
      if (norm == 0.0 || W_.is_active(n_eq_ + j)) continue;
      const double v = W_.s_in(j) / norm;
      if (v < worst) {
        worst = v;
        p = n_eq_ + j;
      }
    }
  }
  const int lb0 = n_eq_ + n_in_;
  const int ub0 = lb0 + n_;
  for (int k = 0; k < n_; ++k) {
    const double vl = x_(k) - P_.lb(k);
    if (vl < worst && !W_.is_active(lb0 + k)) {
      worst = vl;
      p = lb0 + k;
    }
    const double vu = P_.ub(k) - x_(k);
    if (vu < worst && !W_.is_active(ub0 + k)) {
      worst = vu;
      p = ub0 + k;
    }
  }
  return p;
}

void GiSolve::finish(QpStatus status) {
  out_.status = status;
  out_.y_eq.setZero();
  out_.y_in.setZero();
  out_.y_bnd.setZero();
  for (int j = 0; j < q_; ++j) {
    const int id = W_.active(j);
    const double y = W_.u(j) / rowNorm(id);
    const QpConstraintRef ref = decodeConstraintId(dims_, id);
    switch (ref.kind) {
      case QpConstraintKind::Equality: out_.y_eq(ref.index) = y; break;
      case QpConstraintKind::Inequality: out_.y_in(ref.index) = y; break;
      case QpConstraintKind::LowerBound: out_.y_bnd(ref.index) += y; break;
      case QpConstraintKind::UpperBound: out_.y_bnd(ref.index) -= y; break;
    }
    out_.active(j) = id;
  }
  for (int j = q_; j < out_.active.size(); ++j) out_.active(j) = -1;
  out_.n_active = q_;
  out_.iterations = iterations_;
  W_.tmp.head(n_).noalias() = P_.H * x_;
  out_.objective = 0.5 * x_.dot(W_.tmp.head(n_)) + P_.g.dot(x_);
}

void GiSolve::fail(QpStatus status, const char* field) {
  out_.status = status;
  out_.invalid_field = field;
  out_.x.setZero();
  out_.y_eq.setZero();
  out_.y_in.setZero();
  out_.y_bnd.setZero();
  out_.active.setConstant(-1);
  out_.n_active = 0;
  out_.iterations = 0;
  out_.objective = 0.0;
}

void GiSolve::run(std::span<const int> warm_active) {
  out_.invalid_field = nullptr;
  out_.warm_rows_kept = 0;
  if (const char* field = validate(warm_active)) {
    // only touch the result's vectors when they have the expected sizes
    if (field == std::string_view("result")) {
      out_.status = QpStatus::InvalidInput;
      out_.invalid_field = field;
      return;
    }
    fail(QpStatus::InvalidInput, field);
    return;
  }
  // copy the warm ids first: they may alias out_.active
  const int n_warm = static_cast<int>(warm_active.size());
  for (int w = 0; w < n_warm; ++w) W_.warm(w) = warm_active[static_cast<std::size_t>(w)];

  if (!factorHessian()) {
    fail(QpStatus::NotPositiveDefinite, nullptr);
    return;
  }
  prepareRows();
  W_.is_active.head(m_).setZero();
  q_ = 0;
  iterations_ = 0;

  // unconstrained minimum x = -H^-1 g = -J J' g
  {
    const auto J = W_.J.topLeftCorner(n_, n_);
    W_.tmp.head(n_).noalias() = J.transpose() * P_.g;
    x_.noalias() = J * W_.tmp.head(n_);
    x_ *= -1.0;
  }

  // a zero inequality row 0 >= d is either always true or never
  for (int j = 0; j < n_in_; ++j) {
    if (W_.c_norm(j) == 0.0 && P_.d_in(j) > S_.feasibility_tol) {
      finish(QpStatus::Infeasible);
      return;
    }
  }

  // equalities: always a full step, of either sign
  for (int i = 0; i < n_eq_; ++i) {
    const double tol = S_.feasibility_tol * xScale();
    if (W_.a_norm(i) == 0.0) {
      if (std::abs(P_.b_eq(i)) <= tol) continue;
      finish(QpStatus::Infeasible);
      return;
    }
    const double rhs = loadNormal(i);
    computeStep();
    const double s = W_.np.head(n_).dot(x_) - rhs;
    if (dependent()) {
      if (std::abs(s) <= tol) continue;  // redundant copy of earlier rows
      finish(QpStatus::Infeasible);
      return;
    }
    const double t = -s / W_.z.head(n_).dot(W_.np.head(n_));
    x_ += t * W_.z.head(n_);
    W_.u.head(q_) -= t * W_.r.head(q_);
    W_.u(q_) = t;
    addActive(i);
  }

  if (n_warm > 0) warmStart(n_warm);

  const int max_iterations =
      S_.max_iterations > 0 ? S_.max_iterations : 10 * (n_ + n_eq_ + n_in_ + 2 * n_);

  // dual loop
  for (;;) {
    const int p = mostViolated();
    if (p < 0) {
      finish(QpStatus::Optimal);
      return;
    }
    const double rhs = loadNormal(p);
    double sp = W_.np.head(n_).dot(x_) - rhs;
    double u_plus = 0.0;
    for (;;) {
      if (iterations_ >= max_iterations) {
        finish(QpStatus::MaxIterations);
        return;
      }
      computeStep();
      // partial step: the first active inequality whose multiplier reaches zero
      double t1 = kInf;
      int k_drop = -1;
      for (int j = 0; j < q_; ++j) {
        if (W_.active(j) < n_eq_) continue;
        const double rj = W_.r(j);
        if (rj > kRTiny) {
          const double ratio = std::max(0.0, W_.u(j)) / rj;
          if (ratio < t1) {
            t1 = ratio;
            k_drop = j;
          }
        }
      }
      // full step: the step that makes p active (none if np is dependent on the active rows)
      const bool full_possible = !dependent();
      const double t2 =
          full_possible ? -sp / W_.z.head(n_).dot(W_.np.head(n_)) : kInf;
      const double t = std::min(t1, t2);
      if (t == kInf) {
        finish(QpStatus::Infeasible);
        return;
      }
      if (full_possible) x_ += t * W_.z.head(n_);
      W_.u.head(q_) -= t * W_.r.head(q_);
      u_plus += t;
      if (full_possible && t2 <= t1) {
        W_.u(q_) = u_plus;
        addActive(p);
        ++iterations_;
        break;
      }
      dropActive(k_drop);
      ++iterations_;
      // computeStep() depends on J, which the drop changed; the normal np is still p's
      if (full_possible) sp = W_.np.head(n_).dot(x_) - rhs;
    }
  }
}

}  // namespace

QpWorkspace makeQpWorkspace(const QpDims& max_dims) {
  if (max_dims.n < 1 || max_dims.n_eq < 0 || max_dims.n_in < 0) {
    throw std::invalid_argument("makeQpWorkspace: QpDims needs n >= 1 and n_eq, n_in >= 0 (got n=" +
                                std::to_string(max_dims.n) + ", n_eq=" +
                                std::to_string(max_dims.n_eq) + ", n_in=" +
                                std::to_string(max_dims.n_in) + ")");
  }
  const int n = max_dims.n;
  QpWorkspace ws;
  ws.capacity = max_dims;
  ws.L = Eigen::MatrixXd::Zero(n, n);
  ws.J = Eigen::MatrixXd::Zero(n, n);
  ws.R = Eigen::MatrixXd::Zero(n, n);
  ws.AT = Eigen::MatrixXd::Zero(n, max_dims.n_eq);
  ws.CT = Eigen::MatrixXd::Zero(n, max_dims.n_in);
  ws.a_norm = Eigen::VectorXd::Zero(max_dims.n_eq);
  ws.c_norm = Eigen::VectorXd::Zero(max_dims.n_in);
  ws.s_in = Eigen::VectorXd::Zero(max_dims.n_in);
  ws.np = Eigen::VectorXd::Zero(n);
  ws.d = Eigen::VectorXd::Zero(n);
  ws.z = Eigen::VectorXd::Zero(n);
  ws.r = Eigen::VectorXd::Zero(n);
  ws.u = Eigen::VectorXd::Zero(n + 1);
  ws.tmp = Eigen::VectorXd::Zero(n);
  ws.tmp2 = Eigen::VectorXd::Zero(n);
  ws.active = Eigen::VectorXi::Constant(n, -1);
  ws.warm = Eigen::VectorXi::Constant(n, -1);
  ws.is_active = Eigen::VectorXi::Zero(constraintCount(max_dims));
  return ws;
}

void solveQp(const QpProblem& problem, const QpSettings& settings, QpWorkspace& workspace,
             QpResult& result, std::span<const int> warm_active) {
  GiSolve solve(problem, settings, workspace, result);
  solve.run(warm_active);
}

QpHessianFactor makeQpHessianFactor(int n) {
  if (n < 1) {
    throw std::invalid_argument("makeQpHessianFactor: n must be >= 1, got " + std::to_string(n));
  }
  QpHessianFactor f;
  f.n = n;
  f.U = Eigen::MatrixXd::Zero(n, n);
  f.J0 = Eigen::MatrixXd::Zero(n, n);
  return f;
}

bool factorQpHessian(const Eigen::Ref<const Eigen::MatrixXd>& H, const QpSettings& settings,
                     QpHessianFactor& factor) {
  const int n = static_cast<int>(H.rows());
  factor.positive_definite = false;
  if (n < 1 || H.cols() != n || factor.U.rows() < n || factor.U.cols() < n ||
      factor.J0.rows() < n || factor.J0.cols() < n) {
    return false;
  }
  factor.n = n;
  factor.positive_definite = choleskyInverse(H, n, settings.pd_tol, factor.U, factor.J0);
  return factor.positive_definite;
}

void solveQpFactored(const QpProblem& problem, const QpHessianFactor& factor,
                     const QpSettings& settings, QpWorkspace& workspace, QpResult& result,
                     std::span<const int> warm_active) {
  GiSolve solve(problem, settings, workspace, result, &factor);
  solve.run(warm_active);
}

}  // namespace pushsim::control
