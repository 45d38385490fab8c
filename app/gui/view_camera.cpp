#include "app/gui/view_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pushsim::app {

ViewCamera viewFromPreset(const engine::CameraPresetDef& preset) {
  ViewCamera view;
  view.p_WTarget = preset.p_WTarget;
  view.pitch_deg = std::clamp(preset.pitch_deg, -85.0, 85.0);
  view.distance = preset.distance;
  view.fovy_deg = preset.fovy_deg;
  switch (preset.preset) {
    case engine::CameraPreset::Side: view.yaw_deg = -90.0; break;
    case engine::CameraPreset::Front: view.yaw_deg = 0.0; break;
    case engine::CameraPreset::FollowCom:
      view.yaw_deg = preset.yaw_deg;
      view.follow_com = true;
      break;
    case engine::CameraPreset::Free: view.yaw_deg = preset.yaw_deg; break;
  }
  return view;
}

engine::Camera toCamera(const ViewCamera& view, const Eigen::Vector3d& p_WCom) {
  Eigen::Vector3d target = view.p_WTarget;
  if (view.follow_com) target.head<2>() = p_WCom.head<2>();
  return engine::orbitCamera(target, view.yaw_deg, view.pitch_deg, view.distance, view.fovy_deg);
}

void orbitView(ViewCamera& view, double dx_px, double dy_px) {
  constexpr double kDegPerPx = 0.3;
  view.yaw_deg = std::remainder(view.yaw_deg - kDegPerPx * dx_px, 360.0);
  view.pitch_deg = std::clamp(view.pitch_deg + kDegPerPx * dy_px, -85.0, 85.0);
}

void panView(ViewCamera& view, const Eigen::Vector3d& p_WCom, double dx_px, double dy_px,
             int height) {
  if (height <= 0) return;
  const engine::Camera camera = toCamera(view, p_WCom);
  if (view.follow_com) {
    view.p_WTarget = camera.p_WTarget;
    view.follow_com = false;
  }
  const Eigen::Vector3d f = (camera.p_WTarget - camera.p_WEye).normalized();
  const Eigen::Vector3d right = f.cross(camera.up_W).normalized();
  const Eigen::Vector3d up = right.cross(f);
  const double m_per_px =
      2.0 * view.distance * std::tan(0.5 * view.fovy_deg * std::numbers::pi / 180.0) / height;
  // dragging the scene right moves the target left
  view.p_WTarget += (-dx_px * right + dy_px * up) * m_per_px;
}

void zoomView(ViewCamera& view, double wheel_steps) {
  view.distance = std::clamp(view.distance * std::pow(0.9, wheel_steps), 0.3, 40.0);
}

}  // namespace pushsim::app
