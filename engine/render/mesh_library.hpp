#pragma once
// The meshes a frame can use, by id: the unit primitives first (in PrimitiveMesh order),
// then mesh files in the order they were first used. GL-free; the renderer keeps one.
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/render/draw_list.hpp"
#include "engine/render/mesh_data.hpp"

namespace pushsim::engine {

class MeshLibrary {
 public:
  MeshLibrary();

  /// The id of the instance's mesh; a mesh file is loaded on first use and cached by path.
  /// @throws std::runtime_error naming the file if it is missing or unreadable.
  int idFor(const DrawInstance& instance);
  /// Loads a mesh file now. @throws as idFor().
  int idForPath(const std::string& path);

  const MeshData& mesh(int id) const { return meshes_[static_cast<std::size_t>(id)]; }
  /// Whether the mesh is a closed, outward-wound solid whose back faces can be culled.
  bool closed(int id) const { return id < kPrimitiveMeshCount && id != static_cast<int>(PrimitiveMesh::Quad); }
  int size() const { return static_cast<int>(meshes_.size()); }

 private:
  std::vector<MeshData> meshes_;
  std::unordered_map<std::string, int> by_path_;
};

}  // namespace pushsim::engine
