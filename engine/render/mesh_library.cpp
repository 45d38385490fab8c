#include "engine/render/mesh_library.hpp"

#include "engine/render/mesh_loader.hpp"

namespace pushsim::engine {

MeshLibrary::MeshLibrary() {
  // tessellations chosen for 720p: markers and joints are at most a few dozen pixels wide,
  // and every vertex is transformed on the CPU each frame
  meshes_.push_back(unitBox());
  meshes_.push_back(unitSphere(18, 12));
  meshes_.push_back(unitCylinder(20));
  meshes_.push_back(unitCone(20));
  meshes_.push_back(unitQuad());
}

int MeshLibrary::idForPath(const std::string& path) {
  const auto found = by_path_.find(path);
  if (found != by_path_.end()) return found->second;
  meshes_.push_back(loadMeshFile(path));
  const int id = static_cast<int>(meshes_.size() - 1);
  by_path_.emplace(path, id);
  return id;
}

int MeshLibrary::idFor(const DrawInstance& instance) {
  if (instance.mesh_path == nullptr) return static_cast<int>(instance.primitive);
  return idForPath(*instance.mesh_path);
}

}  // namespace pushsim::engine
