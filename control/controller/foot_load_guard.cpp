#include "control/controller/foot_load_guard.hpp"

#include <Eigen/Dense>
#include <stdexcept>

#include "control/model/mass_factorization.hpp"

namespace pushsim::control {

FootLoadGuardData::FootLoadGuardData(const Model& model, const FootLoadGuard& guard)
    : data(model),
      cdata(model, guard.feet),
      e(Eigen::VectorXd::Zero(guard.feet.rows)),
      w(Eigen::VectorXd::Zero(guard.feet.rows)),
      u(Eigen::VectorXd::Zero(model.nv)),
      a{Eigen::VectorXd::Zero(model.nj), Eigen::VectorXd::Zero(model.nj)},
      normal_force(Eigen::VectorXd::Zero(2)) {}

FootLoadGuard makeFootLoadGuard(const Model& model, const std::string& left_sole,
                                const std::string& right_sole, bool enabled, double min_force) {
  FootLoadGuard g;
  g.enabled = enabled;
  g.min_force = min_force;
  g.feet = makeContactSet(model, {{left_sole, ContactType::Flat}, {right_sole, ContactType::Flat}});
  const Eigen::VectorXd effort = model.effortLimits();
  if (!(effort.array() > 0.0).all()) {
    throw std::invalid_argument("foot load guard: every joint needs an effort limit > 0 in the URDF");
  }
  g.effort_sq = effort.cwiseAbs2();
  return g;
}

int applyFootLoadGuard(const Model& model, const FootLoadGuard& guard, FootLoadGuardData& gd,
                       const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& tau) {
  if (!guard.enabled) return 0;
  if (!contactDynamics(model, gd.data, guard.feet, gd.cdata, q, v, tau)) return 0;
  int violated[2];
  int n = 0;
  for (int i = 0; i < 2; ++i) {
    const int row = guard.feet.contacts[i].row + 2;  // world z of the sole's force
    gd.normal_force[i] = gd.cdata.fc[row];
    if (gd.normal_force[i] >= guard.min_force) continue;
    // a_i = -S L^-1 D^-1 Y G^-1 e_i  (M^-1 Jc^T = L^-1 D^-1 L^-T Jc^T = L^-1 YD)
    gd.e.setZero();
    gd.e[row] = 1.0;
    gd.w = gd.cdata.G_llt.solve(gd.e);
    gd.u.noalias() = gd.cdata.YD * gd.w;
    solveLInPlace(gd.data, gd.u);
    gd.a[n] = -gd.u.tail(model.nj);
    violated[n++] = i;
  }
  if (n == 0) return 0;
  // dtau = W^-1 A^T lambda with (A W^-1 A^T) lambda = f_min - f_A, solved in closed form
  const auto Wa0 = gd.a[0].cwiseProduct(guard.effort_sq);
  const double r0 = guard.min_force - gd.normal_force[violated[0]];
  if (n == 1) {
    const double s = gd.a[0].dot(Wa0);
    if (!(s > 0.0)) return 0;
    tau.noalias() += (r0 / s) * Wa0;
    return 1;
  }
  const auto Wa1 = gd.a[1].cwiseProduct(guard.effort_sq);
  const double r1 = guard.min_force - gd.normal_force[violated[1]];
  const double s00 = gd.a[0].dot(Wa0), s01 = gd.a[0].dot(Wa1), s11 = gd.a[1].dot(Wa1);
  const double det = s00 * s11 - s01 * s01;
  if (!(det > 1e-12 * s00 * s11)) return 0;
  const double l0 = (s11 * r0 - s01 * r1) / det;
  const double l1 = (s00 * r1 - s01 * r0) / det;
  tau.noalias() += l0 * Wa0 + l1 * Wa1;
  return 2;
}

}  // namespace pushsim::control
