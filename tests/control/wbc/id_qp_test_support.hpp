#pragma once
// Shared set-up of the ID-QP tests: the humanoid (the robot of scenarios/walk_in_place.yaml,
// assets/humanoid/humanoid.urdf in its postures), and independent checks of a solution
// (computed from the model, not from the QP's rows).
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/urdf_parser.hpp"
#include "control/wbc/id_qp.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control::testing {

inline IdQpFrames humanoidIdQpFrames() {
  IdQpFrames f;
  f.torso = "chest";
  f.hand = "l_palm";
  return f;
}

struct IdQpFixture {
  Model model = parseUrdfFile(humanoidUrdfPath());
  std::map<std::string, Posture> postures = loadHumanoidPostures(model);
  IdQpModel idm = makeIdQpModel(model, humanoidIdQpFrames(), SoleRectangle{}, SoleRectangle{});
  IdQpDef def = defaultIdQpDef();
  IdQpWorkspace ws{model, idm};
  IdQpResult out = makeIdQpResult(model);

  const Eigen::VectorXd& posture(const std::string& name) const { return postures.at(name).q; }
};

inline bool stands(SupportState s, int sole) { return supports(s, sole == 0 ? Side::Left : Side::Right); }

/// A velocity with the standing soles at rest: random in the null space of their Jacobians,
/// of norm `scale`.
inline Eigen::VectorXd restingSoleVelocity(const Model& model, const IdQpModel& idm, const Eigen::VectorXd& q,
                                           SupportState support, unsigned seed, double scale) {
  Data d(model);
  forwardKinematics(model, d, q);
  const int c = support == SupportState::Double ? 2 : 1;
  Eigen::MatrixXd Jc(6 * c, model.nv), J(6, model.nv);
  int row = 0;
  for (int s = 0; s < 2; ++s) {
    if (!stands(support, s)) continue;
    frameJacobian(model, d, idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned, J);
    Jc.middleRows(row, 6) = J;
    row += 6;
  }
  const Eigen::MatrixXd K = Eigen::FullPivLU<Eigen::MatrixXd>(Jc).kernel();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd z(K.cols());
  for (int k = 0; k < z.size(); ++k) z[k] = u(rng);
  Eigen::VectorXd v = K * z;
  return scale * v / v.norm();
}

/// max |M qdd + h - S^T tau - sum_i J_i^T f_i| over all nv rows [N, N m].
inline double dynamicsResidual(const Model& model, const IdQpModel& idm, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, const IdQpResult& out) {
  Data d(model);
  Eigen::VectorXd r = rnea(model, d, q, v, out.qdd);
  r.tail(model.nj) -= out.tau;
  Eigen::MatrixXd J(6, model.nv);
  for (int s = 0; s < 2; ++s) {
    frameJacobian(model, d, idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned, J);
    r -= J.transpose() * out.wrench[s];  // zero for a swinging sole
  }
  return r.cwiseAbs().maxCoeff();
}

/// The largest violations of the physical constraints, each in its own unit (positive =
/// violated; 0 when all hold).
struct Violations {
  double min_force = 0.0;  // [N]
  double cop = 0.0;        // distance of the CoP outside the shrunk rectangle [m]
  double friction = 0.0;   // |f_t| - mu f_n [N]
  double torsion = 0.0;    // |n_z| - rho f_n [N m]
  double effort = 0.0;     // |tau_j| - effort_fraction e_j [N m]
  double max() const { return std::max({min_force, cop, friction, torsion, effort}); }
};

inline Violations violations(const Model& model, const IdQpModel& idm, const IdQpDef& def,
                             const Eigen::VectorXd& q, SupportState support, const IdQpResult& out) {
  Data d(model);
  forwardKinematics(model, d, q);
  Violations v;
  for (int s = 0; s < 2; ++s) {
    if (!stands(support, s)) continue;
    const Eigen::Isometry3d X = framePlacement(model, d, idm.feet.sole_frame[s]);
    const Eigen::Vector3d f = X.linear().transpose() * out.wrench[s].head<3>();
    const Eigen::Vector3d n = X.linear().transpose() * out.wrench[s].tail<3>();
    const SoleRectangle& r = idm.feet.sole[s];
    const double m = def.contact.margin;
    v.min_force = std::max(v.min_force, def.contact.min_force - f.z());
    const double x = -n.y() / f.z(), y = n.x() / f.z();
    v.cop = std::max({v.cop, r.x_min + m - x, x - (r.x_max - m), r.y_min + m - y, y - (r.y_max - m)});
    const double mu = def.contact.friction;
    v.friction = std::max({v.friction, std::abs(f.x()) - mu * f.z(), std::abs(f.y()) - mu * f.z()});
    v.torsion = std::max(v.torsion, std::abs(n.z()) - def.torsion * f.z());
  }
  const Eigen::VectorXd e = def.effort_fraction * model.effortLimits();
  v.effort = std::max(0.0, (out.tau.cwiseAbs() - e).maxCoeff());
  return v;
}

/// J qdd + Jdot v of a frame (LocalWorldAligned) [m/s^2; rad/s^2].
inline Vector6d frameAcceleration(const Model& model, int frame, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& v, const Eigen::VectorXd& qdd) {
  Data d(model);
  forwardKinematics(model, d, q, v);
  Eigen::MatrixXd J(6, model.nv);
  frameJacobian(model, d, frame, ReferenceFrame::LocalWorldAligned, J);
  return J * qdd + frameJdotV(model, d, frame, ReferenceFrame::LocalWorldAligned);
}

/// J_Com qdd + Jdot_Com v [m/s^2].
inline Eigen::Vector3d comAcceleration(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                       const Eigen::VectorXd& qdd) {
  Data d(model);
  computeCentroidalDynamics(model, d, q, v);
  return (d.A_G.topRows(3) * qdd + d.dA_G_v.head<3>()) / d.mass;
}

}  // namespace pushsim::control::testing
