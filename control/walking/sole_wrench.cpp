#include "control/walking/sole_wrench.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/model/so3.hpp"

namespace pushsim::control {

void validateContactForceDistributionDef(const ContactForceDistributionDef& def) {
  auto positive = [](double x, const char* name) {
    if (!(std::isfinite(x) && x > 0.0)) {
      throw std::invalid_argument(std::string("contact force distribution: ") + name + " must be > 0");
    }
  };
  positive(def.tangential_weight, "tangential_weight");
  positive(def.normal_weight, "normal_weight");
  positive(def.cop_length, "cop_length");
  positive(def.friction, "friction");
  if (!(std::isfinite(def.min_force) && def.min_force >= 0.0)) {
    throw std::invalid_argument("contact force distribution: min_force must be >= 0 [N]");
  }
  if (!(std::isfinite(def.margin) && def.margin >= 0.0)) {
    throw std::invalid_argument("contact force distribution: margin must be >= 0 [m]");
  }
}

void soleWrenchRows(const SoleRectangle& sole, const Eigen::Matrix3d& R_WS, double min_force,
                    double margin, double friction, Eigen::Ref<Eigen::MatrixXd> C,
                    Eigen::Ref<Eigen::VectorXd> d) {
  const Eigen::RowVector3d sx = R_WS.col(0).transpose(), sy = R_WS.col(1).transpose(),
                           sz = R_WS.col(2).transpose();
  const Eigen::RowVector3d zero = Eigen::RowVector3d::Zero();
  const double x_lo = sole.x_min + margin, x_hi = sole.x_max - margin;
  const double y_lo = sole.y_min + margin, y_hi = sole.y_max - margin;
  const double mu = friction;
  // CoP x = -n_y / f_n, y = n_x / f_n (a flat sole on the ground, moments at its origin)
  C.row(0) << sz, zero;
  C.row(1) << -x_lo * sz, -sy;
  C.row(2) << x_hi * sz, sy;
  C.row(3) << -y_lo * sz, sx;
  C.row(4) << y_hi * sz, -sx;
  C.row(5) << mu * sz + sx, zero;
  C.row(6) << mu * sz - sx, zero;
  C.row(7) << mu * sz + sy, zero;
  C.row(8) << mu * sz - sy, zero;
  d.setZero();
  d[0] = min_force;
}

void soleTorsionRows(const Eigen::Matrix3d& R_WS, double torsion, Eigen::Ref<Eigen::MatrixXd> C,
                     Eigen::Ref<Eigen::VectorXd> d) {
  const Eigen::RowVector3d sz = R_WS.col(2).transpose();
  C.row(0) << torsion * sz, -sz;
  C.row(1) << torsion * sz, sz;
  d.setZero();
}

// [f; n_c] = T [f; n], T = [I 0; -[c - o]x I], cost = [f; n]^T T^T W T [f; n]
Matrix6d soleWrenchCost(const ContactForceDistributionDef& def, const Eigen::Matrix3d& R_WS,
                        const Eigen::Vector3d& d_W) {
  Matrix6d T = Matrix6d::Identity();
  T.block<3, 3>(3, 0) = -skew(d_W);
  const Eigen::Matrix3d Wf = R_WS * Eigen::Vector3d(def.tangential_weight, def.tangential_weight,
                                                    def.normal_weight).asDiagonal() * R_WS.transpose();
  Matrix6d W = Matrix6d::Zero();
  W.block<3, 3>(0, 0) = Wf;
  W.block<3, 3>(3, 3).diagonal().setConstant(1.0 / (def.cop_length * def.cop_length));
  return T.transpose() * W * T;
}

Eigen::Vector2d soleCop(const Vector6d& wrench, const Eigen::Matrix3d& R_WS) {
  const Eigen::Vector3d f_S = R_WS.transpose() * wrench.head<3>();
  const Eigen::Vector3d n_S = R_WS.transpose() * wrench.tail<3>();
  if (!(f_S.z() > 0.0)) return Eigen::Vector2d::Constant(std::nan(""));
  return {-n_S.y() / f_S.z(), n_S.x() / f_S.z()};
}

}  // namespace pushsim::control
