#pragma once
// The robot's URDF visuals as Scene geometry, at the body poses of the current state.
// This is the one place the renderer meets the control Model; the poses come from the
// caller (the physics world, or control/model's forward kinematics), never from Bullet.
#include <Eigen/Geometry>
#include <vector>

#include "control/model/model.hpp"
#include "engine/render/scene.hpp"

namespace pushsim::engine {

/// Appends one SceneGeometry per model.visuals entry, posed at X_WB[body] * X_BG, with the
/// URDF's colour and mesh scale. Mesh paths are the model's (absolute).
/// @pre X_WB.size() == model.bodies.size()
/// @throws std::invalid_argument if X_WB has the wrong size.
void appendModelVisuals(const control::Model& model, const std::vector<Eigen::Isometry3d>& X_WB,
                        std::vector<SceneGeometry>& out);

}  // namespace pushsim::engine
