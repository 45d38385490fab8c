#include "engine/render/scene.hpp"

#include <cmath>
#include <cstdio>

namespace pushsim::engine {

SceneGeometry makeBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& X_WG, Rgba color) {
  SceneGeometry g;
  g.kind = GeometryKind::Box;
  g.box_size = size;
  g.X_WG = X_WG;
  g.color = color;
  return g;
}

SceneGeometry makeSphere(double radius, const Eigen::Vector3d& p_WG, Rgba color) {
  SceneGeometry g;
  g.kind = GeometryKind::Sphere;
  g.radius = radius;
  g.X_WG = Eigen::Isometry3d::Identity();
  g.X_WG.translation() = p_WG;
  g.color = color;
  return g;
}

SceneGeometry makeCylinder(double radius, double length, const Eigen::Isometry3d& X_WG,
                           Rgba color) {
  SceneGeometry g;
  g.kind = GeometryKind::Cylinder;
  g.radius = radius;
  g.length = length;
  g.X_WG = X_WG;
  g.color = color;
  return g;
}

SceneGeometry makeCapsule(double radius, double length, const Eigen::Isometry3d& X_WG,
                          Rgba color) {
  SceneGeometry g = makeCylinder(radius, length, X_WG, color);
  g.kind = GeometryKind::Capsule;
  return g;
}

SceneGeometry makeMesh(const std::string& path, const Eigen::Vector3d& scale,
                       const Eigen::Isometry3d& X_WG, Rgba color) {
  SceneGeometry g;
  g.kind = GeometryKind::Mesh;
  g.mesh_path = path;
  g.mesh_scale = scale;
  g.X_WG = X_WG;
  g.color = color;
  return g;
}

SceneGeometry makeGround(double top_z, double extent, double grid_cell) {
  constexpr double kThickness = 0.1;  // [m]
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.translation() = Eigen::Vector3d(0.0, 0.0, top_z - 0.5 * kThickness);
  SceneGeometry g = makeBox(Eigen::Vector3d(extent, extent, kThickness), X_WG,
                            Rgba{0.42f, 0.47f, 0.52f, 1.0f});
  g.grid_cell = grid_cell;
  g.casts_shadow = false;
  return g;
}

std::string formatForce(double newtons) {
  char buffer[32];
  if (std::abs(newtons) >= 100.0) {
    std::snprintf(buffer, sizeof buffer, "%.0f N", newtons);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.1f N", newtons);
  }
  return buffer;
}

}  // namespace pushsim::engine
