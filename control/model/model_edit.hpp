#pragma once
// Changes to a Model made before it is frozen, e.g. a payload strapped to a link.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "control/model/model.hpp"

namespace pushsim::control {

/// A copy of `model` with a point mass `mass` [kg] fixed at p_F [m] in frame `frame`,
/// merged into the inertia of the frame's body (thesis sec. 3.5.2: 10 kg on the torso).
/// @throws std::invalid_argument on a bad frame index, mass <= 0 or a non-finite point.
Model addPointMass(const Model& model, int frame, double mass, const Eigen::Vector3d& p_F);

/// A copy of `model` with a new frame `name` at X_PF in frame `parent` (on its body), e.g. a
/// sole frame a URDF does not have.
/// @throws std::invalid_argument on a bad parent index, a name in use or a non-finite pose.
Model addFrame(const Model& model, const std::string& name, int parent, const Eigen::Isometry3d& X_PF);

/// A copy of `model` with a collision box of full extents `size` [m] at X_FG in frame
/// `frame`, on the frame's body (a sole when the URDF's collision shapes are meshes).
/// @throws std::invalid_argument on a bad frame index, a size that is not positive or a
///   non-finite pose.
Model addCollisionBox(const Model& model, int frame, const Eigen::Isometry3d& X_FG,
                      const Eigen::Vector3d& size);

/// A copy of `model` without its mesh collision elements (the physics takes primitives).
Model withoutCollisionMeshes(const Model& model);

}  // namespace pushsim::control
