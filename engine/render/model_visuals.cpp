#include "engine/render/model_visuals.hpp"

#include <stdexcept>
#include <string>

namespace pushsim::engine {

void appendModelVisuals(const control::Model& model, const std::vector<Eigen::Isometry3d>& X_WB,
                        std::vector<SceneGeometry>& out) {
  if (X_WB.size() != model.bodies.size()) {
    throw std::invalid_argument("appendModelVisuals: " + std::to_string(X_WB.size()) +
                                " body poses for model '" + model.name + "' with " +
                                std::to_string(model.bodies.size()) + " bodies");
  }
  for (const control::Geometry& g : model.visuals) {
    const Eigen::Isometry3d X_WG = X_WB[static_cast<std::size_t>(g.body)] * g.X_BG;
    const Rgba color{static_cast<float>(g.rgba[0]), static_cast<float>(g.rgba[1]),
                     static_cast<float>(g.rgba[2]), static_cast<float>(g.rgba[3])};
    const control::Shape& s = g.shape;
    switch (s.type) {
      case control::Shape::Type::Box:
        out.push_back(makeBox(s.size, X_WG, color));
        break;
      case control::Shape::Type::Sphere:
        out.push_back(makeSphere(s.size.x(), X_WG.translation(), color));
        break;
      case control::Shape::Type::Cylinder:
        // the model stores (radius, length) like URDF, along the geometry's z
        out.push_back(makeCylinder(s.size.x(), s.size.y(), X_WG, color));
        break;
      case control::Shape::Type::Mesh:
        out.push_back(makeMesh(s.mesh_path, s.mesh_scale, X_WG, color));
        break;
    }
  }
}

}  // namespace pushsim::engine
