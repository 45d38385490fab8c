#pragma once
// The meshes a frame can use, by id: the unit primitives first (in PrimitiveMesh order),
// then mesh files in the order they were first used. Spheres, cylinders and cones come in
// several tessellations picked by their size on screen; every mesh has a coarse copy for
// casting shadows. GL-free; the renderer keeps one library for its lifetime.
#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/render/draw_list.hpp"
#include "engine/render/mesh_data.hpp"

namespace pushsim::engine {

class MeshLibrary {
 public:
  /// Levels of detail of the round primitives, by projected radius [px]: below 3, 10, 30, above.
  static constexpr int kLevels = 4;

  MeshLibrary();

  /// The id of the instance's mesh; a mesh file is loaded on first use and cached by path.
  /// @throws std::runtime_error naming the file if it is missing or unreadable.
  int idFor(const DrawInstance& instance);
  /// Loads a mesh file now. @throws as idFor().
  int idForPath(const std::string& path);

  /// The mesh to draw for `id` when its radius covers `radius_px` pixels on screen.
  const MeshData& mesh(int id, float radius_px = 1e9f) const;
  /// The mesh of a shadow receiver (ground, wall): boxes and quads split into a grid, so
  /// that the fog computed per vertex follows the distance; other meshes unchanged.
  const MeshData& receiverMesh(int id) const;
  /// The coarse copy used for shadows.
  const MeshData& shadowMesh(int id) const;
  /// Centre and half extents of the mesh's axis-aligned bounding box, in its own frame.
  const Eigen::Vector3f& boundsCentre(int id) const { return meshes_[static_cast<std::size_t>(id)].centre; }
  const Eigen::Vector3f& boundsHalf(int id) const { return meshes_[static_cast<std::size_t>(id)].half; }
  /// Whether the mesh is a closed, outward-wound solid whose back faces can be culled:
  /// all primitives but the quad, and mesh files that pass isClosedOutward().
  bool closed(int id) const { return meshes_[static_cast<std::size_t>(id)].closed; }
  /// Whether the mesh has levels of detail (sphere, cylinder, cone).
  bool round(int id) const;
  int size() const { return static_cast<int>(meshes_.size()); }

 private:
  struct Entry {
    std::vector<MeshData> levels;  // kLevels for round primitives, else one
    MeshData shadow;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    Eigen::Vector3f half = Eigen::Vector3f::Zero();
    bool closed = true;
  };
  void add(Entry entry);
  std::vector<Entry> meshes_;
  MeshData box_grid_;
  MeshData quad_grid_;
  std::unordered_map<std::string, int> by_path_;
};

}  // namespace pushsim::engine
