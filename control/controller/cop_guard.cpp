#include "control/controller/cop_guard.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"

namespace pushsim::control {
namespace {

// a joint axis this close to the ankle centre passes through it [m]
constexpr double kAnkleAxisTolerance = 1e-6;

}  // namespace

FootGuard makeFootGuard(const Model& model, const Eigen::VectorXd& q, const std::string& sole_frame) {
  FootGuard g;
  g.sole_frame = sole_frame;
  const int frame = model.frameIndex(sole_frame);
  const int foot = model.frames[frame].body;
  const Eigen::Isometry3d X_BS = model.frames[frame].X_BF;
  const Eigen::Isometry3d X_SB = X_BS.inverse();
  Data data(model);
  forwardKinematics(model, data, q);
  const Eigen::Isometry3d X_WS = data.X_WB[foot] * X_BS;
  g.X_WS = X_WS;

  // the ankle: the foot's own joint origin. Its pitch and roll joints are the nearest joints
  // of the foot's chain whose axes pass through it along the sole's y and x axes: whatever
  // the chain (three ankle joints, two, or a leg without ankle roll), only a joint turning
  // the sole about the ankle centre enters the moment balance below
  g.p_SAnkle = X_SB.translation();
  const Eigen::Vector3d p_WAnkle = X_WS * g.p_SAnkle;
  for (int b = foot; b > 0; b = model.bodies[b].parent) {
    const Eigen::Vector3d u_W = data.X_WB[b].linear() * model.bodies[b].axis_B;
    const Eigen::Vector3d r_W = p_WAnkle - data.X_WB[b].translation();
    if ((r_W - r_W.dot(u_W) * u_W).norm() > kAnkleAxisTolerance) continue;
    const Eigen::Vector3d u_S = X_WS.linear().transpose() * u_W;
    // the axes may be tilted by the other ankle joint (a one-foot posture rolls the ankle):
    // the sign is then the axis component along the sole axis, which scales the moment
    if (g.pitch_joint < 0 && std::abs(u_S.y()) > 0.9) {
      g.pitch_joint = b - 1;
      g.pitch_sign = u_S.y();
    } else if (g.roll_joint < 0 && std::abs(u_S.x()) > 0.9) {
      g.roll_joint = b - 1;
      g.roll_sign = u_S.x();
    }
  }
  const SpatialInertia& I = model.bodies[foot].inertia;
  g.p_SFoot = X_SB * I.p_BCom;
  g.foot_weight = I.mass * model.gravity_W.norm();

  // the sole: the lowest face of the foot's collision boxes, in the sole frame
  std::vector<Eigen::Vector3d> corners;
  for (const Geometry& geom : model.collisions) {
    if (geom.body != foot || geom.shape.type != Shape::Type::Box) continue;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d h = 0.5 * geom.shape.size;
      const Eigen::Vector3d p_G((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(), (c & 4 ? 1 : -1) * h.z());
      corners.push_back(X_SB * (geom.X_BG * p_G));
    }
  }
  if (corners.empty()) {
    throw std::invalid_argument("CoP guard: the foot of '" + sole_frame + "' has no collision box");
  }
  double z_min = corners.front().z();
  for (const Eigen::Vector3d& c : corners) z_min = std::min(z_min, c.z());
  bool first = true;
  for (const Eigen::Vector3d& c : corners) {
    if (c.z() > z_min + 1e-4) continue;
    if (first) {
      g.x_min = g.x_max = c.x();
      g.y_min = g.y_max = c.y();
      first = false;
    }
    g.x_min = std::min(g.x_min, c.x());
    g.x_max = std::max(g.x_max, c.x());
    g.y_min = std::min(g.y_min, c.y());
    g.y_max = std::max(g.y_max, c.y());
  }
  return g;
}

namespace {

// the moment balance terms of the foot weight, in moment components (see the header)
double pitchWeight(const FootGuard& f) { return -(f.p_SFoot.x() - f.p_SAnkle.x()) * f.foot_weight; }
double rollWeight(const FootGuard& f) { return (f.p_SFoot.y() - f.p_SAnkle.y()) * f.foot_weight; }

// joint torque interval of a moment-component interval [m0, m1] for the axis component s
// (|s| in [0.9, 1]): tau s in [m0, m1]
Eigen::Vector2d torqueInterval(double m0, double m1, double s) {
  return s > 0 ? Eigen::Vector2d(m0 / s, m1 / s) : Eigen::Vector2d(m1 / s, m0 / s);
}

}  // namespace

void footTorqueBounds(const FootGuard& f, double fz, double margin, const Eigen::Vector2d& b,
                      Eigen::Vector2d& pitch, Eigen::Vector2d& roll) {
  fz = std::max(0.0, fz);
  const Eigen::Vector3d& a = f.p_SAnkle;
  // the sole shrunk by the margin, never past its centre
  const double xc = 0.5 * (f.x_min + f.x_max), yc = 0.5 * (f.y_min + f.y_max);
  const double x_lo = std::min(f.x_min + margin, xc), x_hi = std::max(f.x_max - margin, xc);
  const double y_lo = std::min(f.y_min + margin, yc), y_hi = std::max(f.y_max - margin, yc);
  const double mp = pitchWeight(f) + b[0];
  const double mr = rollWeight(f) + b[1];
  pitch = torqueInterval((x_lo - a.x()) * fz + mp, (x_hi - a.x()) * fz + mp, f.pitch_sign);
  roll = torqueInterval(-(y_hi - a.y()) * fz + mr, -(y_lo - a.y()) * fz + mr, f.roll_sign);
}

Eigen::Vector2d footTorqueOffset(const FootGuard& f, const FootReading& r,
                                 const Eigen::Vector2d& tau_prev) {
  if (!r.cop_W.allFinite() || !(r.normal_force > 0.0)) return Eigen::Vector2d::Zero();
  const Eigen::Vector3d c = f.X_WS.inverse() * r.cop_W;
  const Eigen::Vector3d& a = f.p_SAnkle;
  const double pitch = f.pitch_sign * tau_prev[0] - ((c.x() - a.x()) * r.normal_force + pitchWeight(f));
  const double roll = f.roll_sign * tau_prev[1] - (-(c.y() - a.y()) * r.normal_force + rollWeight(f));
  return Eigen::Vector2d(pitch, roll);
}

int applyCopGuard(const CopGuard& guard, const FootReading* readings, CopGuardState& state,
                  Eigen::VectorXd& tau) {
  if (!guard.enabled) return 0;
  int clamped = 0;
  for (std::size_t i = 0; i < guard.feet.size() && i < 2; ++i) {
    const FootGuard& f = guard.feet[i];
    const Eigen::Vector2d b =
        state.has_prev ? footTorqueOffset(f, readings[i], state.tau_prev[i]) : Eigen::Vector2d::Zero();
    Eigen::Vector2d pitch, roll;
    footTorqueBounds(f, readings[i].normal_force, guard.margin, b, pitch, roll);
    // a sole axis without an ankle joint is not clamped (nothing at the ankle turns it)
    double tp = 0.0, tr = 0.0;
    if (f.pitch_joint >= 0) {
      tp = std::clamp(tau[f.pitch_joint], pitch[0], pitch[1]);
      clamped += tp != tau[f.pitch_joint];
      tau[f.pitch_joint] = tp;
    }
    if (f.roll_joint >= 0) {
      tr = std::clamp(tau[f.roll_joint], roll[0], roll[1]);
      clamped += tr != tau[f.roll_joint];
      tau[f.roll_joint] = tr;
    }
    state.tau_prev[i] = Eigen::Vector2d(tp, tr);
  }
  state.has_prev = true;
  return clamped;
}

}  // namespace pushsim::control
