#include "engine/render/camera.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pushsim::engine {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

Camera orbitCamera(const Eigen::Vector3d& p_WTarget, double yaw_deg, double pitch_deg,
                   double distance, double fovy_deg) {
  if (!(distance > 0.0)) throw std::invalid_argument("orbitCamera: distance must be > 0");
  if (!(std::abs(pitch_deg) < 90.0)) {
    throw std::invalid_argument("orbitCamera: |pitch_deg| must be < 90");
  }
  const double yaw = yaw_deg * kDegToRad;
  const double pitch = pitch_deg * kDegToRad;
  Camera camera;
  camera.p_WTarget = p_WTarget;
  camera.p_WEye = p_WTarget + distance * Eigen::Vector3d(std::cos(pitch) * std::cos(yaw),
                                                         std::cos(pitch) * std::sin(yaw),
                                                         std::sin(pitch));
  camera.up_W = Eigen::Vector3d::UnitZ();
  camera.fovy_deg = fovy_deg;
  return camera;
}

Camera presetCamera(const CameraPresetDef& def, const Eigen::Vector3d& p_WCom) {
  switch (def.preset) {
    case CameraPreset::Side:
      return orbitCamera(def.p_WTarget, -90.0, def.pitch_deg, def.distance, def.fovy_deg);
    case CameraPreset::Front:
      return orbitCamera(def.p_WTarget, 0.0, def.pitch_deg, def.distance, def.fovy_deg);
    case CameraPreset::FollowCom:
      return orbitCamera(Eigen::Vector3d(p_WCom.x(), p_WCom.y(), def.p_WTarget.z()), def.yaw_deg,
                         def.pitch_deg, def.distance, def.fovy_deg);
    case CameraPreset::Free:
      return orbitCamera(def.p_WTarget, def.yaw_deg, def.pitch_deg, def.distance, def.fovy_deg);
  }
  throw std::invalid_argument("presetCamera: unknown preset");
}

Eigen::Matrix4d viewMatrix(const Camera& camera) {
  const Eigen::Vector3d f = (camera.p_WTarget - camera.p_WEye).normalized();
  Eigen::Vector3d s = f.cross(camera.up_W);
  // looking straight along up: any perpendicular keeps the matrix a rotation
  if (s.squaredNorm() < 1e-12) s = f.unitOrthogonal();
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(camera.p_WEye);
  view(1, 3) = -u.dot(camera.p_WEye);
  view(2, 3) = f.dot(camera.p_WEye);
  return view;
}

Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect) {
  const double t = 1.0 / std::tan(0.5 * camera.fovy_deg * kDegToRad);
  const double n = camera.z_near;
  const double f = camera.z_far;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = t / aspect;
  proj(1, 1) = t;
  proj(2, 2) = -(f + n) / (f - n);
  proj(2, 3) = -2.0 * f * n / (f - n);
  proj(3, 2) = -1.0;
  return proj;
}

std::optional<Eigen::Vector2d> projectToPixel(const Camera& camera, int width, int height,
                                              const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip = projectionMatrix(camera, static_cast<double>(width) / height) *
                               viewMatrix(camera) * p_W.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1.0 || ndc.z() > 1.0) return std::nullopt;
  return Eigen::Vector2d(0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height);
}

Eigen::ParametrizedLine<double, 3> pixelRay(const Camera& camera, int width, int height, double x,
                                            double y) {
  const Eigen::Matrix4d inverse =
      (projectionMatrix(camera, static_cast<double>(width) / height) * viewMatrix(camera)).inverse();
  const Eigen::Vector4d ndc(2.0 * x / width - 1.0, 1.0 - 2.0 * y / height, 1.0, 1.0);
  const Eigen::Vector4d far_W = inverse * ndc;
  const Eigen::Vector3d direction = (far_W.head<3>() / far_W.w() - camera.p_WEye).normalized();
  return Eigen::ParametrizedLine<double, 3>(camera.p_WEye, direction);
}

}  // namespace pushsim::engine
