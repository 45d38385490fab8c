#pragma once
// Operations on SpatialInertia that are needed when building and using a Model.
#include "control/model/model.hpp"

namespace pushsim::control {

/// Mass properties of two bodies rigidly joined, both expressed in the same frame
/// (parallel-axis theorem about the combined centre of mass).
SpatialInertia combine(const SpatialInertia& a, const SpatialInertia& b);

/// Rotational inertia about the frame origin: I_Com + m (|c|^2 I - c c^T) [kg m^2].
Eigen::Matrix3d inertiaAboutOrigin(const SpatialInertia& inertia);

}  // namespace pushsim::control
