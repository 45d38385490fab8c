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

Model addFrame(const Model& model, const std::string& name, int parent, const Eigen::Isometry3d& X_PF) {
  if (parent < 0 || parent >= static_cast<int>(model.frames.size())) {
    throw std::invalid_argument("addFrame: no frame " + std::to_string(parent));
  }
  if (model.findFrame(name) >= 0) throw std::invalid_argument("addFrame: the model has a frame '" + name + "' already");
  if (!X_PF.matrix().allFinite()) throw std::invalid_argument("addFrame: the pose must be finite");
  Model out = model;
  const Frame& p = model.frames[parent];
  out.frames.push_back(Frame{name, p.body, p.X_BF * X_PF});
  return out;
}

Model addCollisionBox(const Model& model, int frame, const Eigen::Isometry3d& X_FG,
                      const Eigen::Vector3d& size) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size())) {
    throw std::invalid_argument("addCollisionBox: no frame " + std::to_string(frame));
  }
  if (!(size.array() > 0.0).all() || !size.allFinite() || !X_FG.matrix().allFinite()) {
    throw std::invalid_argument("addCollisionBox: the size must be positive and the pose finite");
  }
  Model out = model;
  const Frame& f = model.frames[frame];
  Geometry box;
  box.link = f.name;
  box.body = f.body;
  box.X_BG = f.X_BF * X_FG;
  box.shape.type = Shape::Type::Box;
  box.shape.size = size;
  out.collisions.push_back(box);
  return out;
}

Model withoutCollisionMeshes(const Model& model) {
  Model out = model;
  out.collisions.clear();
  for (const Geometry& g : model.collisions) {
    if (g.shape.type != Shape::Type::Mesh) out.collisions.push_back(g);
  }
  return out;
}

}  // namespace pushsim::control
