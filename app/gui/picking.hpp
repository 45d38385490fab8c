#pragma once
// Picking the robot body under the mouse: a ray from the eye through the pixel, against the
// robot's collision primitives (boxes, spheres, capped cylinders) at their current poses.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "control/model/model.hpp"
#include "engine/render/camera.hpp"

namespace pushsim::app {

using Ray = Eigen::ParametrizedLine<double, 3>;

/// The ray from the eye through pixel (x, y) of a width x height view (x right, y down from
/// the top-left corner, the convention of engine::projectToPixel). Unit direction.
/// @pre width, height > 0
Ray mouseRay(const engine::Camera& camera, int width, int height, double x, double y);

/// Distance along `ray` (unit direction) to the first hit of each primitive, or empty.
/// The primitives sit in frame G (pose X_WG) with the size conventions of control::Shape:
/// a box of full extents `size`, a sphere of `radius`, a cylinder along G's z of full `length`.
std::optional<double> rayBox(const Ray& ray, const Eigen::Isometry3d& X_WG,
                             const Eigen::Vector3d& size);
std::optional<double> raySphere(const Ray& ray, const Eigen::Vector3d& p_WCenter, double radius);
std::optional<double> rayCylinder(const Ray& ray, const Eigen::Isometry3d& X_WG, double radius,
                                  double length);

/// What the mouse hit on the robot.
struct PickHit {
  int geometry = -1;        // index into Model::collisions
  std::string link;         // the URDF link the collision was declared on
  double distance = 0.0;    // along the ray [m]
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // hit point in world [m]
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  // the same point in the link frame [m]
};

/// The nearest collision primitive of `model` hit by `ray`, its bodies at poses X_WB (one
/// per body). Meshes are skipped (the humanoid's collisions are primitives).
/// @pre X_WB.size() == model.bodies.size()
std::optional<PickHit> pickBody(const control::Model& model,
                                const std::vector<Eigen::Isometry3d>& X_WB, const Ray& ray);

}  // namespace pushsim::app
