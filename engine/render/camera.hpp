#pragma once
// A pinhole camera in the world frame, the presets used for videos, and the matrices the
// renderer (and GUI picking) derive from it.
#include <Eigen/Geometry>
#include <optional>

namespace pushsim::engine {

/// A perspective camera looking from p_WEye at p_WTarget.
struct Camera {
  Eigen::Vector3d p_WEye{2.6, -2.2, 1.5};     ///< eye position [m]
  Eigen::Vector3d p_WTarget{0.0, 0.0, 0.75};  ///< point at the image centre [m]
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  double fovy_deg = 40.0;  ///< vertical field of view [deg]
  double z_near = 0.05;    ///< near clip distance [m]
  double z_far = 60.0;     ///< far clip distance [m]
};

/// A camera orbiting `p_WTarget`.
/// @param yaw_deg    heading of the eye as seen from the target, about +z from +x [deg]
///                   (0: eye in front of a robot facing +x; -90: eye on the robot's right)
/// @param pitch_deg  elevation of the eye above the target's horizontal plane [deg]
/// @param distance   eye-target distance [m], > 0
/// @throws std::invalid_argument if distance <= 0 or |pitch_deg| >= 90
Camera orbitCamera(const Eigen::Vector3d& p_WTarget, double yaw_deg, double pitch_deg,
                   double distance, double fovy_deg = 40.0);

enum class CameraPreset {
  Side,       ///< fixed, from the robot's right (-y) looking towards +y
  Front,      ///< fixed, from in front (+x) looking towards -x
  FollowCom,  ///< orbit at `yaw_deg` whose target follows the CoM horizontally
  Free,       ///< orbit at `yaw_deg`, `pitch_deg` around the fixed `p_WTarget`
};

struct CameraPresetDef {
  CameraPreset preset = CameraPreset::Free;
  Eigen::Vector3d p_WTarget{0.0, 0.0, 0.75};  ///< fixed target; FollowCom keeps its z [m]
  double yaw_deg = -35.0;   ///< FollowCom and Free only [deg]
  double pitch_deg = 14.0;  ///< [deg]
  double distance = 3.2;    ///< [m]
  double fovy_deg = 40.0;   ///< [deg]
};

inline CameraPresetDef defaultCameraPresetDef() { return {}; }

/// The camera of a preset at this frame. Stateless, so a replayed run gives the same frames.
/// @param p_WCom  current CoM [m]; used by FollowCom only
Camera presetCamera(const CameraPresetDef& def, const Eigen::Vector3d& p_WCom);

/// World-to-camera transform (OpenGL convention: camera looks along its -z, y up).
Eigen::Matrix4d viewMatrix(const Camera& camera);
/// OpenGL perspective projection (clip z in [-w, w]). @pre aspect = width / height > 0.
Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect);

/// Where p_W appears in a width x height image: x right, y down from the top-left corner,
/// in pixels (pixel i spans [i, i+1)); points outside the field of view give coordinates
/// outside [0, width) x [0, height). Empty if the point is behind the eye or clipped by the
/// near/far planes.
std::optional<Eigen::Vector2d> projectToPixel(const Camera& camera, int width, int height,
                                              const Eigen::Vector3d& p_W);

/// The ray through pixel (x, y) (same convention as projectToPixel), e.g. for picking the
/// body under the mouse: it starts at the eye and has a unit direction.
Eigen::ParametrizedLine<double, 3> pixelRay(const Camera& camera, int width, int height, double x,
                                            double y);

}  // namespace pushsim::engine
