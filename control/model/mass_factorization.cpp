#include "control/model/mass_factorization.hpp"

#include <cmath>

#include "control/model/checks.hpp"

namespace pushsim::control {

bool factorizeMassMatrix(const Model& model, Data& data) {
  detail::checkData("factorizeMassMatrix", model, data);
  const int nv = data.nv;
  const int* anc = data.ancestors.data();
  const int* begin = data.ancestor_begin.data();
  double* L = data.L_values.data();
  // gather the tree pattern of M: row k on its ancestors, and the diagonal
  for (int k = 0; k < nv; ++k) {
    data.D[k] = data.M(k, k);
    for (int s = begin[k]; s < begin[k + 1]; ++s) L[s] = data.M(k, anc[s]);
  }
  bool ok = true;
  // eliminate from the leaves up (Featherstone's LTDL, table 6.3): dof k updates only its
  // ancestors' rows. The p-th ancestor i of k has k's remaining ancestors as its own, so each
  // update is a contiguous axpy of row k's tail into row i.
  for (int k = nv - 1; k >= 0; --k) {
    const double d = data.D[k];
    if (!(d > 0.0) || !std::isfinite(d)) {
      ok = false;
      data.Dinv[k] = 0.0;
      continue;
    }
    const double dinv = 1.0 / d;
    data.Dinv[k] = dinv;
    double* Lk = L + begin[k];
    const int len = begin[k + 1] - begin[k];
    for (int p = 0; p < len; ++p) {
      const int i = anc[begin[k] + p];
      const double lki = Lk[p];
      const double a = lki * dinv;
      double* Li = L + begin[i] - (p + 1);  // Li[r] = L(i, anc_k[r]) for r > p
      data.D[i] -= a * lki;
      for (int r = p + 1; r < len; ++r) Li[r] -= a * Lk[r];
      Lk[p] = a;
    }
  }
  if (!ok) ++data.numeric_warnings;
  return ok;
}

void solveLTransposeInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x) {
  detail::checkSize("solveLTransposeInPlace", "x", x.size(), data.nv);
  const int* anc = data.ancestors.data();
  const int* begin = data.ancestor_begin.data();
  const double* L = data.L_values.data();
  for (int k = data.nv - 1; k >= 0; --k) {
    const double xk = x[k];
    if (xk == 0.0) continue;
    for (int s = begin[k]; s < begin[k + 1]; ++s) x[anc[s]] -= L[s] * xk;
  }
}

void solveLInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x) {
  detail::checkSize("solveLInPlace", "x", x.size(), data.nv);
  const int* anc = data.ancestors.data();
  const int* begin = data.ancestor_begin.data();
  const double* L = data.L_values.data();
  for (int k = 0; k < data.nv; ++k) {
    double xk = x[k];
    for (int s = begin[k]; s < begin[k + 1]; ++s) xk -= L[s] * x[anc[s]];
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
