#include "control/model/gravity_compensation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/model/checks.hpp"
#include "control/model/dynamics.hpp"

namespace pushsim::control {
namespace {

void checkShares(const ContactSet& set, const Eigen::Ref<const Eigen::VectorXd>& share,
                 const GravityCompensationDef& def) {
  detail::checkSize("gravityCompensation", "load_share", share.size(),
                    static_cast<Eigen::Index>(set.contacts.size()));
  if (!(def.cop_length > 0.0) || !std::isfinite(def.cop_length)) {
    throw std::invalid_argument("gravityCompensation: cop_length must be > 0 [m]");
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < share.size(); ++i) {
    if (!(share[i] >= 0.0) || !std::isfinite(share[i])) {
      throw std::invalid_argument("gravityCompensation: load_share[" + std::to_string(i) +
                                  "] must be finite and >= 0");
    }
    sum += share[i];
  }
  if (std::abs(sum - 1.0) > 1e-9) {
    throw std::invalid_argument("gravityCompensation: load_share sums to " + std::to_string(sum) +
                                ", not 1");
  }
}

}  // namespace

GravityCompensationResult gravityCompensation(const Model& model, Data& data, const ContactSet& set,
                                              ContactData& cdata,
                                              const Eigen::Ref<const Eigen::VectorXd>& q,
                                              const Eigen::Ref<const Eigen::VectorXd>& load_share,
                                              const GravityCompensationDef& def) {
  checkShares(set, load_share, def);
  computeGeneralizedGravity(model, data, q);
  contactJacobian(model, data, set, cdata);

  const int n = static_cast<int>(set.contacts.size());
  const double gravity = model.gravity_W.norm();
  const double weight = model.total_mass * gravity;  // [N]
  const Eigen::Vector3d up = -model.gravity_W / gravity;

  // the contact whose load row is implied by the balance: the most loaded one
  int implied = 0;
  for (int i = 1; i < n; ++i) {
    if (load_share[i] > load_share[implied]) implied = i;
  }

  // W^-1: (load)^2 for forces, (load L)^2 for moments; zero for unloaded contacts, which
  // makes their forces zero
  const double L = def.cop_length;
  for (int i = 0; i < n; ++i) {
    const Contact& c = set.contacts[i];
    const double load = load_share[i] * weight;
    cdata.W_inv.segment(c.row, 3).setConstant(load * load);
    if (c.type == ContactType::Flat) cdata.W_inv.segment(c.row + 3, 3).setConstant(load * load * L * L);
  }

  // A fc = b: balance rows, then the load rows of every contact but the implied one
  cdata.A.setZero();
  cdata.A.topRows<6>() = cdata.Jc.leftCols<6>().transpose();
  cdata.b.head<6>() = data.g.head<6>();
  int row = 6;
  for (int i = 0; i < n; ++i) {
    if (i == implied) continue;
    cdata.A.block<1, 3>(row, set.contacts[i].row) = up.transpose();
    cdata.b[row] = load_share[i] * weight;
    ++row;
  }
  cdata.AW.noalias() = cdata.A * cdata.W_inv.asDiagonal();
  cdata.K.noalias() = cdata.AW * cdata.A.transpose();
  // an unloaded contact's load row is 0 = 0: give it a unit pivot so that K stays regular
  row = 6;
  for (int i = 0; i < n; ++i) {
    if (i == implied) continue;
    if (load_share[i] == 0.0) cdata.K(row, row) = 1.0;
    ++row;
  }
  cdata.K_ldlt.compute(cdata.K);
  cdata.lambda = cdata.K_ldlt.solve(cdata.b);
  cdata.fc0.noalias() = cdata.AW.transpose() * cdata.lambda;

  GravityCompensationResult result;
  cdata.lambda.noalias() = cdata.A * cdata.fc0;  // reuse as A fc0
  result.residual = cdata.lambda.size() > 0 ? (cdata.lambda - cdata.b).cwiseAbs().maxCoeff() : 0.0;
  result.feasible = cdata.K_ldlt.info() == Eigen::Success && std::isfinite(result.residual) &&
                    result.residual <= def.tolerance * weight;

  cdata.gen_force.noalias() = cdata.Jc.transpose() * cdata.fc0;
  cdata.tau0 = data.g.tail(model.nj) - cdata.gen_force.tail(model.nj);
  return result;
}

}  // namespace pushsim::control
