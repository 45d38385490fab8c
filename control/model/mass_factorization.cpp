#include "control/model/mass_factorization.hpp"

#include <cmath>

#include "control/model/checks.hpp"

namespace pushsim::control {

bool factorizeMassMatrix(const Model& model, Data& data) {
  detail::checkData("factorizeMassMatrix", model, data);
  const int nv = data.nv;
  Eigen::MatrixXd& L = data.L;
  // copy the tree pattern of M's lower triangle; the other entries of L stay zero
  for (int k = 0; k < nv; ++k) {
    for (int i = k; i >= 0; i = data.dof_parent[i]) L(k, i) = data.M(k, i);
  }
  bool ok = true;
  // eliminate from the leaves up: dof k only updates its ancestors' rows (Featherstone's
  // LTDL, table 6.3), which keeps the tree pattern
  for (int k = nv - 1; k >= 0; --k) {
    const double d = L(k, k);
    if (!(d > 0.0) || !std::isfinite(d)) {
      ok = false;
      data.Dinv[k] = 0.0;
      continue;
    }
    const double dinv = 1.0 / d;
    data.Dinv[k] = dinv;
    for (int i = data.dof_parent[k]; i >= 0; i = data.dof_parent[i]) {
      const double a = L(k, i) * dinv;
      for (int j = i; j >= 0; j = data.dof_parent[j]) L(i, j) -= a * L(k, j);
      L(k, i) = a;
    }
  }
  if (!ok) ++data.numeric_warnings;
  return ok;
}

void solveLTransposeInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x) {
  detail::checkSize("solveLTransposeInPlace", "x", x.size(), data.nv);
  for (int k = data.nv - 1; k >= 0; --k) {
    const double xk = x[k];
    if (xk == 0.0) continue;
    for (int i = data.dof_parent[k]; i >= 0; i = data.dof_parent[i]) x[i] -= data.L(k, i) * xk;
  }
}

void solveLInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x) {
  detail::checkSize("solveLInPlace", "x", x.size(), data.nv);
  for (int k = 0; k < data.nv; ++k) {
    double xk = x[k];
    for (int i = data.dof_parent[k]; i >= 0; i = data.dof_parent[i]) xk -= data.L(k, i) * x[i];
    x[k] = xk;
  }
}

void solveMassInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x) {
  detail::checkSize("solveMassInPlace", "x", x.size(), data.nv);
  solveLTransposeInPlace(data, x);
  x.array() *= data.Dinv.array();
  solveLInPlace(data, x);
}

}  // namespace pushsim::control
