#include "control/model/model_edit.hpp"

#include <cmath>
#include <stdexcept>

#include "control/model/spatial_inertia_ops.hpp"

namespace pushsim::control {

Model addPointMass(const Model& model, int frame, double mass, const Eigen::Vector3d& p_F) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size())) {
    throw std::invalid_argument("addPointMass: no frame " + std::to_string(frame));
  }
  if (!(mass > 0.0) || !std::isfinite(mass) || !p_F.allFinite()) {
    throw std::invalid_argument("addPointMass: the mass must be positive and the point finite");
  }
  Model out = model;
  const Frame& f = model.frames[frame];
  SpatialInertia point;
  point.mass = mass;
  point.p_BCom = f.X_BF * p_F;
  Body& body = out.bodies[f.body];
  body.inertia = combine(body.inertia, point);
  out.total_mass += mass;
  return out;
}

}  // namespace pushsim::control
