#pragma once
// The GUI's camera: an orbit about a target, moved with the mouse (orbit, pan, zoom), and
// reset to the presets that videos use (engine/render/camera.hpp).
#include <Eigen/Core>

#include "engine/render/camera.hpp"

namespace pushsim::app {

struct ViewCamera {
  Eigen::Vector3d p_WTarget{0.0, 0.0, 0.75};  // [m]
  double yaw_deg = -35.0;    // heading of the eye about +z, from +x [deg]
  double pitch_deg = 14.0;   // elevation of the eye [deg], within +-85
  double distance = 3.2;     // eye-target distance [m]
  double fovy_deg = 40.0;    // [deg]
  bool follow_com = false;   // the target follows the CoM horizontally
};

/// The view of a preset: Side and Front become orbits at yaw -90 and 0 deg, FollowCom follows.
ViewCamera viewFromPreset(const engine::CameraPresetDef& preset);

/// The camera for this frame.
engine::Camera toCamera(const ViewCamera& view, const Eigen::Vector3d& p_WCom);

/// Orbit by a mouse motion of (dx, dy) pixels: right turns the eye left about the target,
/// down raises it. The pitch stays within +-85 deg.
void orbitView(ViewCamera& view, double dx_px, double dy_px);

/// Moves the target in the view plane so that the point under the mouse follows it, for a
/// view `height` pixels high; stops following the CoM.
void panView(ViewCamera& view, const Eigen::Vector3d& p_WCom, double dx_px, double dy_px,
             int height);

/// Zooms by mouse-wheel steps: each step towards the target shortens the distance by 10 %.
/// The distance stays within [0.3, 40] m.
void zoomView(ViewCamera& view, double wheel_steps);

}  // namespace pushsim::app
