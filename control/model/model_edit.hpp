#pragma once
// Changes to a Model made before it is frozen, e.g. a payload strapped to a link.
#include <Eigen/Core>

#include "control/model/model.hpp"

namespace pushsim::control {

/// A copy of `model` with a point mass `mass` [kg] fixed at p_F [m] in frame `frame`,
/// merged into the inertia of the frame's body (thesis sec. 3.5.2: 10 kg on the torso).
/// @throws std::invalid_argument on a bad frame index, mass <= 0 or a non-finite point.
Model addPointMass(const Model& model, int frame, double mass, const Eigen::Vector3d& p_F);

}  // namespace pushsim::control
