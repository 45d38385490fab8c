#include "engine/render/mesh_library.hpp"

#include <algorithm>

#include "engine/render/mesh_loader.hpp"

namespace pushsim::engine {
namespace {

void bounds(const MeshData& mesh, Eigen::Vector3f& lo, Eigen::Vector3f& hi) {
  lo = Eigen::Vector3f::Constant(1e30f);
  hi = -lo;
  for (const MeshVertex& v : mesh.vertices) {
    const Eigen::Vector3f p(v.position[0], v.position[1], v.position[2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

int levelFor(float radius_px) {
  if (radius_px < 3.0f) return 0;
  if (radius_px < 10.0f) return 1;
  if (radius_px < 30.0f) return 2;
  return 3;
}

}  // namespace

void MeshLibrary::add(Entry entry) {
  Eigen::Vector3f lo;
  Eigen::Vector3f hi;
  bounds(entry.levels.back(), lo, hi);
  entry.centre = 0.5f * (lo + hi);
  entry.half = 0.5f * (hi - lo);
  meshes_.push_back(std::move(entry));
}

MeshLibrary::MeshLibrary() {
  // every vertex is transformed on the CPU and every small triangle costs llvmpipe a few
  // pixel stamps, so round shapes get as few facets as their size on screen allows
  Entry box;
  box.levels = {unitBox()};
  box.shadow = unitBox();
  add(std::move(box));
  Entry sphere;
  sphere.levels = {unitSphere(8, 5), unitSphere(12, 8), unitSphere(18, 12), unitSphere(28, 18)};
  sphere.shadow = unitSphere(12, 8);
  add(std::move(sphere));
  Entry cylinder;
  cylinder.levels = {unitCylinder(6), unitCylinder(10), unitCylinder(18), unitCylinder(28)};
  cylinder.shadow = unitCylinder(10);
  add(std::move(cylinder));
  Entry cone;
  cone.levels = {unitCone(6), unitCone(10), unitCone(18), unitCone(28)};
  cone.shadow = unitCone(10);
  add(std::move(cone));
  Entry quad;
  quad.levels = {unitQuad()};
  quad.shadow = unitQuad();
  quad.closed = false;
  add(std::move(quad));

  // 4 x 4 cells put a vertex every 10 m on the default 40 m ground: the fog varies slowly
  // enough for that, and every extra triangle of a large face costs llvmpipe edge stamps
  constexpr int kReceiverCells = 4;
  box_grid_ = unitBoxGrid(kReceiverCells);
  // the quad is the box's top face moved down to z = 0
  const std::size_t face = static_cast<std::size_t>((kReceiverCells + 1) * (kReceiverCells + 1));
  const std::size_t top = 4 * face;  // faces are +x, -x, +y, -y, +z, -z
  quad_grid_.vertices.assign(box_grid_.vertices.begin() + static_cast<std::ptrdiff_t>(top),
                             box_grid_.vertices.begin() + static_cast<std::ptrdiff_t>(top + face));
  for (MeshVertex& v : quad_grid_.vertices) v.position[2] = 0.0f;
  const std::size_t per_face = box_grid_.indices.size() / 6;
  for (std::size_t k = 4 * per_face; k < 5 * per_face; ++k) {
    quad_grid_.indices.push_back(box_grid_.indices[k] - static_cast<std::uint32_t>(top));
  }
}

const MeshData& MeshLibrary::receiverMesh(int id) const {
  if (id == static_cast<int>(PrimitiveMesh::Box)) return box_grid_;
  if (id == static_cast<int>(PrimitiveMesh::Quad)) return quad_grid_;
  return mesh(id);
}

bool MeshLibrary::round(int id) const {
  return id == static_cast<int>(PrimitiveMesh::Sphere) ||
         id == static_cast<int>(PrimitiveMesh::Cylinder) || id == static_cast<int>(PrimitiveMesh::Cone);
}

const MeshData& MeshLibrary::mesh(int id, float radius_px) const {
  const std::vector<MeshData>& levels = meshes_[static_cast<std::size_t>(id)].levels;
  return levels[std::min(static_cast<std::size_t>(levelFor(radius_px)), levels.size() - 1)];
}

const MeshData& MeshLibrary::shadowMesh(int id) const {
  return meshes_[static_cast<std::size_t>(id)].shadow;
}

int MeshLibrary::idForPath(const std::string& path) {
  const auto found = by_path_.find(path);
  if (found != by_path_.end()) return found->second;
  Entry entry;
  entry.levels.push_back(loadMeshFile(path));
  entry.closed = isClosedOutward(entry.levels[0]);
  // a shadow only shows the silhouette: about 8 cells across the mesh keep its outline
  Eigen::Vector3f lo;
  Eigen::Vector3f hi;
  bounds(entry.levels[0], lo, hi);
  const float extent = (hi - lo).maxCoeff();
  entry.shadow = extent > 0.0f ? simplifyByClustering(entry.levels[0], extent / 8.0f) : entry.levels[0];
  add(std::move(entry));
  const int id = static_cast<int>(meshes_.size() - 1);
  by_path_.emplace(path, id);
  return id;
}

int MeshLibrary::idFor(const DrawInstance& instance) {
  if (instance.mesh_path == nullptr) return static_cast<int>(instance.primitive);
  return idForPath(*instance.mesh_path);
}

}  // namespace pushsim::engine
