#include "engine/render/frame_geometry.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace pushsim::engine {
namespace {

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// appends one instance's mesh, transformed to the world; false for a degenerate matrix
bool appendInstance(const DrawInstance& instance, const MeshData& mesh, FrameGeometry& out) {
  const Eigen::Matrix3f A = instance.M_WL.leftCols<3>();
  const float det = A.determinant();
  if (!(std::abs(det) > 1e-15f) || !std::isfinite(det)) return false;
  const Eigen::Vector3f t = instance.M_WL.col(3);
  // normals transform with the inverse transpose, which handles non-uniform scale
  const Eigen::Matrix3f N = A.inverse().transpose();
  const Eigen::Vector3f scale = A.colwise().norm().transpose();
  const bool grid = instance.grid_cell > 0.0f;
  const std::uint8_t color[4] = {toByte(instance.color.r), toByte(instance.color.g),
                                 toByte(instance.color.b), toByte(instance.color.a)};
  const std::uint8_t params[4] = {toByte(instance.emissive), toByte(instance.specular),
                                  static_cast<std::uint8_t>(instance.casts_shadow ? 255 : 0), 0};
  const auto base = static_cast<std::uint32_t>(out.vertices.size());
  for (const MeshVertex& v : mesh.vertices) {
    const Eigen::Vector3f p_L(v.position[0], v.position[1], v.position[2]);
    const Eigen::Vector3f n_L(v.normal[0], v.normal[1], v.normal[2]);
    const Eigen::Vector3f p = A * p_L + t;
    Eigen::Vector3f n = N * n_L;
    const float length = n.norm();
    if (length > 0.0f) n /= length;
    WorldVertex w;
    w.position[0] = p.x();
    w.position[1] = p.y();
    w.position[2] = p.z();
    w.normal[0] = n.x();
    w.normal[1] = n.y();
    w.normal[2] = n.z();
    std::copy(color, color + 4, w.color);
    std::copy(params, params + 4, w.params);
    if (grid) {
      // metric coordinates on the face, along the two axes that span it
      int axis = 0;
      n_L.cwiseAbs().maxCoeff(&axis);
      const Eigen::Vector3f q = p_L.cwiseProduct(scale);
      w.grid[0] = q[(axis + 1) % 3];
      w.grid[1] = q[(axis + 2) % 3];
      w.grid[2] = instance.grid_cell;
    } else {
      // the middle of one huge cell: the receiver shader draws no line and no checker
      w.grid[0] = 0.5f;
      w.grid[1] = 0.5f;
      w.grid[2] = 1.0f;
    }
    out.vertices.push_back(w);
  }
  for (std::uint32_t i : mesh.indices) out.indices.push_back(base + i);
  return true;
}

template <typename Filter>
IndexRange appendAll(const std::vector<DrawInstance>& instances, const int* ids, MeshLibrary& meshes,
                     FrameGeometry& out, Filter keep) {
  IndexRange range;
  range.first = static_cast<std::uint32_t>(out.indices.size());
  for (std::size_t i = 0; i < instances.size(); ++i) {
    if (keep(ids[i])) appendInstance(instances[i], meshes.mesh(ids[i]), out);
  }
  range.count = static_cast<std::uint32_t>(out.indices.size()) - range.first;
  return range;
}

// the face of a box (or the top of a quad) that catches the most light becomes the plane:
// largest area times cosine, so a wall's front wins over its narrow top
void addReceiver(const DrawInstance& instance, int mesh_id, const Eigen::Vector3f& towards_light,
                 int stencil, bool ground, FrameGeometry& out) {
  const bool box = mesh_id == static_cast<int>(PrimitiveMesh::Box);
  const bool quad = mesh_id == static_cast<int>(PrimitiveMesh::Quad);
  if (!box && !quad) return;
  const Eigen::Matrix3f A = instance.M_WL.leftCols<3>();
  if (!(std::abs(A.determinant()) > 1e-15f)) return;
  const Eigen::Matrix3f N = A.inverse().transpose();
  const Eigen::Vector3f t = instance.M_WL.col(3);
  float best = 0.0f;
  ShadowReceiver receiver;
  bool found = false;
  for (int axis = 0; axis < 3; ++axis) {
    if (quad && axis != 2) continue;
    const float area = A.col((axis + 1) % 3).norm() * A.col((axis + 2) % 3).norm();
    for (float sign : {1.0f, -1.0f}) {
      if (quad && sign < 0.0f) continue;
      const Eigen::Vector3f n = (N.col(axis) * sign).normalized();
      // the ground receives on its top only; its sides are never seen
      if (ground && n.z() < 0.7f) continue;
      const float facing = n.dot(towards_light);
      // grazing light gives no useful shadow
      if (facing < 0.05f || facing * area <= best) continue;
      best = facing * area;
      const Eigen::Vector3f centre = t + A.col(axis) * (box ? 0.5f * sign : 0.0f);
      receiver.n_W = n;
      receiver.d = n.dot(centre);
      found = true;
    }
  }
  if (!found) return;
  receiver.stencil = stencil;
  receiver.ground = ground;
  out.receivers.push_back(receiver);
}

}  // namespace

void buildFrameGeometry(const DrawList& list, MeshLibrary& meshes, const Eigen::Vector3d& p_WEye,
                        const Eigen::Vector3d& towards_light_W, FrameGeometry& out) {
  // resolve (and load) every mesh before touching `out`, so a bad file leaves it as it was
  std::vector<int>& ids = out.scratch_ids;
  ids.clear();
  for (const auto* pass : {&list.opaque, &list.xray, &list.walls, &list.ground, &list.transparent}) {
    for (const DrawInstance& instance : *pass) ids.push_back(meshes.idFor(instance));
  }

  out.vertices.clear();
  out.indices.clear();
  out.receivers.clear();
  const int* id = ids.data();
  const int* opaque_ids = id;
  const int* xray_ids = opaque_ids + list.opaque.size();
  const int* wall_ids = xray_ids + list.xray.size();
  const int* ground_ids = wall_ids + list.walls.size();
  const int* transparent_ids = ground_ids + list.ground.size();

  auto all = [](int) { return true; };
  out.closed = appendAll(list.opaque, opaque_ids, meshes, out, [&](int m) { return meshes.closed(m); });
  out.open = appendAll(list.opaque, opaque_ids, meshes, out, [&](int m) { return !meshes.closed(m); });
  out.xray = appendAll(list.xray, xray_ids, meshes, out, all);
  out.wall_ranges.clear();
  out.walls.first = static_cast<std::uint32_t>(out.indices.size());
  for (std::size_t i = 0; i < list.walls.size(); ++i) {
    const auto first = static_cast<std::uint32_t>(out.indices.size());
    appendInstance(list.walls[i], meshes.mesh(wall_ids[i]), out);
    out.wall_ranges.push_back(IndexRange{first, static_cast<std::uint32_t>(out.indices.size()) - first});
  }
  out.walls.count = static_cast<std::uint32_t>(out.indices.size()) - out.walls.first;
  out.ground = appendAll(list.ground, ground_ids, meshes, out, all);

  // translucent shapes back to front by the distance of their centres
  std::vector<std::pair<float, int>>& order = out.scratch_order;
  order.clear();
  const Eigen::Vector3f eye = p_WEye.cast<float>();
  for (std::size_t i = 0; i < list.transparent.size(); ++i) {
    order.emplace_back(-(list.transparent[i].M_WL.col(3) - eye).squaredNorm(), static_cast<int>(i));
  }
  std::sort(order.begin(), order.end());
  out.transparent.first = static_cast<std::uint32_t>(out.indices.size());
  for (const auto& [key, i] : order) {
    const auto k = static_cast<std::size_t>(i);
    appendInstance(list.transparent[k], meshes.mesh(transparent_ids[k]), out);
  }
  out.transparent.count = static_cast<std::uint32_t>(out.indices.size()) - out.transparent.first;

  const Eigen::Vector3f towards_light = towards_light_W.normalized().cast<float>();
  for (std::size_t i = 0; i < list.ground.size(); ++i) {
    addReceiver(list.ground[i], ground_ids[i], towards_light, 1, true, out);
  }
  // stencil values are 8 bits: walls beyond the 253rd receive no shadows
  for (std::size_t i = 0; i < list.walls.size() && i < 253; ++i) {
    addReceiver(list.walls[i], wall_ids[i], towards_light, static_cast<int>(2 + i), false, out);
  }
}

}  // namespace pushsim::engine
