#include "control/qp/qp_problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pushsim::control {

namespace {

void checkDims(const QpDims& dims, const char* who) {
  if (dims.n < 1) {
    throw std::invalid_argument(std::string(who) + ": QpDims.n must be >= 1, got " +
                                std::to_string(dims.n));
  }
  if (dims.n_eq < 0) {
    throw std::invalid_argument(std::string(who) + ": QpDims.n_eq must be >= 0, got " +
                                std::to_string(dims.n_eq));
  }
  if (dims.n_in < 0) {
    throw std::invalid_argument(std::string(who) + ": QpDims.n_in must be >= 0, got " +
                                std::to_string(dims.n_in));
  }
}

void checkPositiveTol(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("QpSettings.") + field +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

}  // namespace

QpProblem makeQpProblem(const QpDims& dims) {
  checkDims(dims, "makeQpProblem");
  const double inf = std::numeric_limits<double>::infinity();
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(dims.n, dims.n);
  p.g = Eigen::VectorXd::Zero(dims.n);
  p.A_eq = Eigen::MatrixXd::Zero(dims.n_eq, dims.n);
  p.b_eq = Eigen::VectorXd::Zero(dims.n_eq);
  p.C_in = Eigen::MatrixXd::Zero(dims.n_in, dims.n);
  p.d_in = Eigen::VectorXd::Zero(dims.n_in);
  p.lb = Eigen::VectorXd::Constant(dims.n, -inf);
  p.ub = Eigen::VectorXd::Constant(dims.n, inf);
  return p;
}

QpDims dimsOf(const QpProblem& problem) {
  return QpDims{static_cast<int>(problem.g.size()), static_cast<int>(problem.b_eq.size()),
                static_cast<int>(problem.d_in.size())};
}

int constraintCount(const QpDims& dims) { return dims.n_eq + dims.n_in + 2 * dims.n; }
int equalityId(const QpDims&, int row) { return row; }
int inequalityId(const QpDims& dims, int row) { return dims.n_eq + row; }
int lowerBoundId(const QpDims& dims, int variable) { return dims.n_eq + dims.n_in + variable; }
int upperBoundId(const QpDims& dims, int variable) {
  return dims.n_eq + dims.n_in + dims.n + variable;
}

QpConstraintRef decodeConstraintId(const QpDims& dims, int id) {
  if (id < dims.n_eq) return {QpConstraintKind::Equality, id};
  id -= dims.n_eq;
  if (id < dims.n_in) return {QpConstraintKind::Inequality, id};
  id -= dims.n_in;
  if (id < dims.n) return {QpConstraintKind::LowerBound, id};
  return {QpConstraintKind::UpperBound, id - dims.n};
}

QpSettings defaultQpSettings() { return QpSettings{}; }

void validateQpSettings(const QpSettings& settings) {
  if (settings.max_iterations < 0) {
    throw std::invalid_argument("QpSettings.max_iterations must be >= 0, got " +
                                std::to_string(settings.max_iterations));
  }
  checkPositiveTol(settings.feasibility_tol, "feasibility_tol");
  checkPositiveTol(settings.dependency_tol, "dependency_tol");
  checkPositiveTol(settings.pd_tol, "pd_tol");
  checkPositiveTol(settings.symmetry_tol, "symmetry_tol");
}

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal: return "optimal";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::NotPositiveDefinite: return "not positive definite";
    case QpStatus::MaxIterations: return "max iterations";
    case QpStatus::InvalidInput: return "invalid input";
  }
  return "unknown";
}

QpResult makeQpResult(const QpDims& dims) {
  checkDims(dims, "makeQpResult");
  QpResult r;
  r.x = Eigen::VectorXd::Zero(dims.n);
  r.y_eq = Eigen::VectorXd::Zero(dims.n_eq);
  r.y_in = Eigen::VectorXd::Zero(dims.n_in);
  r.y_bnd = Eigen::VectorXd::Zero(dims.n);
  r.active = Eigen::VectorXi::Constant(dims.n, -1);
  return r;
}

}  // namespace pushsim::control
