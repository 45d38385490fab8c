#include "app/gui/push_gesture.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pushsim::app {

Eigen::Vector3d presetDirection(PresetDirection d) {
  switch (d) {
    case PresetDirection::Front: return Eigen::Vector3d::UnitX();
    case PresetDirection::Back: return -Eigen::Vector3d::UnitX();
    case PresetDirection::Left: return Eigen::Vector3d::UnitY();
    case PresetDirection::Right: return -Eigen::Vector3d::UnitY();
  }
  return Eigen::Vector3d::UnitX();
}

std::optional<Eigen::Vector3d> dragForce(const engine::Camera& camera, int height,
                                         const Eigen::Vector3d& p_WAnchor,
                                         const Eigen::Vector2d& drag_px, bool vertical,
                                         const PushSettings& settings) {
  const double length_px = drag_px.norm();
  if (!(length_px >= settings.dead_zone) || height <= 0) return std::nullopt;
  const Eigen::Vector3d f = (camera.p_WTarget - camera.p_WEye).normalized();
  Eigen::Vector3d right = f.cross(camera.up_W);
  if (right.squaredNorm() < 1e-12) right = f.unitOrthogonal();
  right.normalize();
  Eigen::Vector3d up = right.cross(f);
  if (!vertical) {
    // horizontal aiming: screen up is the viewing direction flattened onto the ground
    right.z() = 0.0;
    up = Eigen::Vector3d(f.x(), f.y(), 0.0);
    if (up.squaredNorm() < 1e-12) up = Eigen::Vector3d(camera.up_W.x(), camera.up_W.y(), 0.0);
    if (right.squaredNorm() < 1e-12 || up.squaredNorm() < 1e-12) return std::nullopt;
    right.normalize();
    up.normalize();
  }
  // metres per pixel at the anchor's depth
  const double depth = std::max((p_WAnchor - camera.p_WEye).dot(f), camera.z_near);
  const double m_per_px =
      2.0 * depth * std::tan(0.5 * camera.fovy_deg * std::numbers::pi / 180.0) / height;
  const Eigen::Vector3d drag_W = (drag_px.x() * right - drag_px.y() * up) * m_per_px;
  const Eigen::Vector3d direction = -drag_W.normalized();
  double magnitude = settings.force_from_drag ? drag_W.norm() / settings.arrow_scale : settings.force;
  magnitude = std::min(magnitude, settings.max_force);
  return direction * magnitude;
}

Eigen::Vector3d stableUnit(const Eigen::Vector3d& direction) {
  if (!(direction.squaredNorm() > 0.0) || !direction.allFinite()) {
    throw std::invalid_argument("the direction must be finite and non-zero");
  }
  // normalised() divides by the rounded norm, so u is a fixed point exactly when its rounded
  // norm is 1: walk the largest entry an ulp at a time until it is
  Eigen::Vector3d u = direction.normalized();
  for (int i = 0; i < 64 && u.normalized() != u; ++i) {
    int k = 0;
    u.cwiseAbs().maxCoeff(&k);
    u[k] = std::nextafter(u[k], u.squaredNorm() > 1.0 ? 0.0 : 2.0 * u[k]);
  }
  if (u.normalized() != u) throw std::logic_error("stableUnit: no fixed point found");
  return u;
}

engine::PushDef makePush(const std::string& name, const std::string& link,
                         const Eigen::Vector3d& p_L, const Eigen::Vector3d& f_W, double start,
                         double duration) {
  engine::PushDef p;
  p.name = name;
  p.link = link;
  p.p_L = p_L;
  p.profile = engine::PushProfileType::Constant;
  if (!(f_W.squaredNorm() > 0.0) || !f_W.allFinite()) {
    throw std::invalid_argument("push '" + name + "': the force must be finite and non-zero");
  }
  p.direction_W = stableUnit(f_W);
  p.force = f_W.norm();
  p.start = start;
  p.duration = duration;
  return p;
}

}  // namespace pushsim::app
