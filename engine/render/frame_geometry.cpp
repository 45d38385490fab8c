#include "engine/render/frame_geometry.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace pushsim::engine {
namespace {

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// which triangles of a closed mesh can be skipped: those facing away from the eye (they
// are hidden by the near side), or away from the light (for shadow casters). Dropping them
// here spares llvmpipe's single-threaded vertex and triangle setup half the work.
struct Cull {
  enum class Mode { None, AwayFromPoint, AwayFromDirection } mode = Mode::None;
  Eigen::Vector3f v = Eigen::Vector3f::Zero();  // the eye [m], or the unit direction to the light
};

// appends one instance's mesh, transformed to the world; false for a degenerate matrix
bool appendInstance(const DrawInstance& instance, const MeshData& mesh, FrameGeometry& out,
                    const Cull& cull = Cull{}) {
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
  // a mirroring transform (negative determinant, e.g. a URDF mesh scaled by -1) turns the
  // winding around: swapping two corners makes the triangles counter-clockwise again
  const bool flip = det < 0.0f;
  const WorldVertex* v = out.vertices.data() + base;
  for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    const std::uint32_t ia = mesh.indices[k];
    const std::uint32_t ib = mesh.indices[flip ? k + 2 : k + 1];
    const std::uint32_t ic = mesh.indices[flip ? k + 1 : k + 2];
    if (cull.mode != Cull::Mode::None) {
      const Eigen::Vector3f a(v[ia].position[0], v[ia].position[1], v[ia].position[2]);
      const Eigen::Vector3f b(v[ib].position[0], v[ib].position[1], v[ib].position[2]);
      const Eigen::Vector3f c(v[ic].position[0], v[ic].position[1], v[ic].position[2]);
      const Eigen::Vector3f n = (b - a).cross(c - a);
      const Eigen::Vector3f toward =
          cull.mode == Cull::Mode::AwayFromPoint ? Eigen::Vector3f(cull.v - a) : cull.v;
      if (!(n.dot(toward) > 0.0f)) continue;
    }
    out.indices.insert(out.indices.end(), {base + ia, base + ib, base + ic});
  }
  return true;
}

// the radius on screen [px] that picks a round primitive's tessellation
float radiusPx(const DrawInstance& instance, const FrameView& view) {
  const float radius = instance.M_WL.col(0).norm();
  const float distance = (instance.M_WL.col(3).cast<double>() - view.p_WEye).cast<float>().norm();
  return radius * static_cast<float>(view.focal_px) / std::max(distance, 1e-3f);
}

const MeshData& meshFor(const DrawInstance& instance, int id, const MeshLibrary& meshes,
                        const FrameView& view) {
  return meshes.round(id) ? meshes.mesh(id, radiusPx(instance, view)) : meshes.mesh(id);
}

Cull eyeCull(const MeshLibrary& meshes, int id, const FrameView& view) {
  Cull cull;
  if (meshes.closed(id)) {
    cull.mode = Cull::Mode::AwayFromPoint;
    cull.v = view.p_WEye.cast<float>();
  }
  return cull;
}

template <typename Filter>
IndexRange appendAll(const std::vector<DrawInstance>& instances, const int* ids,
                     const MeshLibrary& meshes, const FrameView& view, FrameGeometry& out,
                     Filter keep) {
  IndexRange range;
  range.first = static_cast<std::uint32_t>(out.indices.size());
  for (std::size_t i = 0; i < instances.size(); ++i) {
    if (keep(ids[i])) {
      appendInstance(instances[i], meshFor(instances[i], ids[i], meshes, view), out,
                     eyeCull(meshes, ids[i], view));
    }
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
    const int ua = (axis + 1) % 3;
    const int va = (axis + 2) % 3;
    const float area = A.col(ua).norm() * A.col(va).norm();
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
      receiver.centre_W = centre;
      receiver.u_W = A.col(ua).normalized();
      receiver.v_W = A.col(va).normalized();
      receiver.half_u = 0.5f * A.col(ua).norm();
      receiver.half_v = 0.5f * A.col(va).norm();
      found = true;
    }
  }
  if (!found) return;
  receiver.stencil = stencil;
  receiver.ground = ground;
  out.receivers.push_back(receiver);
}

// whether the shadow of a sphere (centre c, radius r) along the light can fall on the face
bool castsOn(const ShadowReceiver& receiver, const Eigen::Vector3f& c, float r,
             const Eigen::Vector3f& towards_light) {
  const float height = receiver.n_W.dot(c) - receiver.d;
  if (height < -r) return false;  // behind the receiver
  const float facing = receiver.n_W.dot(towards_light);
  const Eigen::Vector3f on_plane = c - towards_light * (std::max(height, 0.0f) / facing);
  // the shadow of the sphere stretches by 1 / facing along the light's trace on the plane
  const float reach = r / facing;
  const Eigen::Vector3f offset = on_plane - receiver.centre_W;
  return std::abs(offset.dot(receiver.u_W)) <= receiver.half_u + reach &&
         std::abs(offset.dot(receiver.v_W)) <= receiver.half_v + reach;
}

// the coarse caster meshes, each once, with index lists per receiver it can shadow
void appendCasters(const std::vector<DrawInstance>& instances, const int* ids, bool is_wall,
                   const MeshLibrary& meshes, const Eigen::Vector3f& towards_light,
                   FrameGeometry& out) {
  std::vector<std::vector<std::uint32_t>>& lists = out.scratch_casters;
  std::vector<std::uint32_t>& triangles = out.scratch_triangles;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const DrawInstance& instance = instances[i];
    if (!instance.casts_shadow) continue;
    const int id = ids[i];
    const Eigen::Matrix3f A = instance.M_WL.leftCols<3>();
    const Eigen::Vector3f centre = A * meshes.boundsCentre(id) + instance.M_WL.col(3);
    const float radius = (A.cwiseAbs() * meshes.boundsHalf(id)).norm();
    bool appended = false;
    for (std::size_t k = 0; k < out.receivers.size(); ++k) {
      const ShadowReceiver& receiver = out.receivers[k];
      // walls cast onto the ground, but not onto themselves or each other
      if (is_wall && !receiver.ground) continue;
      if (!castsOn(receiver, centre, radius, towards_light)) continue;
      if (!appended) {
        // flattened along the light, a closed solid's side facing away from the light
        // lands under the side facing it: only the latter is kept
        Cull cull;
        if (meshes.closed(id)) {
          cull.mode = Cull::Mode::AwayFromDirection;
          cull.v = towards_light;
        }
        const std::size_t before = out.indices.size();
        if (!appendInstance(instance, meshes.shadowMesh(id), out, cull)) break;
        // the caster's indices are copied to each receiver's list below
        triangles.assign(out.indices.begin() + static_cast<std::ptrdiff_t>(before), out.indices.end());
        out.indices.resize(before);
        appended = true;
      }
      std::vector<std::uint32_t>& list = lists[2 * k + (meshes.closed(id) ? 0 : 1)];
      list.insert(list.end(), triangles.begin(), triangles.end());
    }
  }
}

}  // namespace

FrameView frameView(const Camera& camera, int height_px) {
  FrameView view;
  view.p_WEye = camera.p_WEye;
  view.focal_px = 0.5 * height_px / std::tan(0.5 * camera.fovy_deg * 3.14159265358979323846 / 180.0);
  return view;
}

void buildFrameGeometry(const DrawList& list, MeshLibrary& meshes, const FrameView& view,
                        const Eigen::Vector3d& towards_light_W, FrameGeometry& out) {
  // resolve (and load) every mesh before touching the streams, so a bad file leaves them
  std::vector<int>& ids = out.scratch_ids;
  ids.clear();
  for (const auto* pass : {&list.opaque, &list.xray, &list.walls, &list.ground, &list.transparent}) {
    for (const DrawInstance& instance : *pass) ids.push_back(meshes.idFor(instance));
  }
  out.vertices.clear();
  out.indices.clear();
  out.receivers.clear();
  const int* opaque_ids = ids.data();
  const int* xray_ids = opaque_ids + list.opaque.size();
  const int* wall_ids = xray_ids + list.xray.size();
  const int* ground_ids = wall_ids + list.walls.size();
  const int* transparent_ids = ground_ids + list.ground.size();

  auto all = [](int) { return true; };
  out.closed = appendAll(list.opaque, opaque_ids, meshes, view, out, [&](int m) { return meshes.closed(m); });
  out.open = appendAll(list.opaque, opaque_ids, meshes, view, out, [&](int m) { return !meshes.closed(m); });
  out.xray = appendAll(list.xray, xray_ids, meshes, view, out, all);
  out.wall_ranges.clear();
  out.walls.first = static_cast<std::uint32_t>(out.indices.size());
  for (std::size_t i = 0; i < list.walls.size(); ++i) {
    const auto first = static_cast<std::uint32_t>(out.indices.size());
    appendInstance(list.walls[i], meshes.receiverMesh(wall_ids[i]), out, eyeCull(meshes, wall_ids[i], view));
    out.wall_ranges.push_back(IndexRange{first, static_cast<std::uint32_t>(out.indices.size()) - first});
  }
  out.walls.count = static_cast<std::uint32_t>(out.indices.size()) - out.walls.first;
  out.ground.first = static_cast<std::uint32_t>(out.indices.size());
  for (std::size_t i = 0; i < list.ground.size(); ++i) {
    appendInstance(list.ground[i], meshes.receiverMesh(ground_ids[i]), out, eyeCull(meshes, ground_ids[i], view));
  }
  out.ground.count = static_cast<std::uint32_t>(out.indices.size()) - out.ground.first;

  // translucent shapes back to front by the distance of their centres
  std::vector<std::pair<float, int>>& order = out.scratch_order;
  order.clear();
  const Eigen::Vector3f eye = view.p_WEye.cast<float>();
  for (std::size_t i = 0; i < list.transparent.size(); ++i) {
    order.emplace_back(-(list.transparent[i].M_WL.col(3) - eye).squaredNorm(), static_cast<int>(i));
  }
  std::sort(order.begin(), order.end());
  out.transparent.first = static_cast<std::uint32_t>(out.indices.size());
  for (const auto& [key, i] : order) {
    const auto k = static_cast<std::size_t>(i);
    appendInstance(list.transparent[k], meshFor(list.transparent[k], transparent_ids[k], meshes, view), out,
                   eyeCull(meshes, transparent_ids[k], view));
  }
  out.transparent.count = static_cast<std::uint32_t>(out.indices.size()) - out.transparent.first;

  const Eigen::Vector3f towards_light = towards_light_W.normalized().cast<float>();
  for (std::size_t i = 0; i < list.ground.size(); ++i) {
    addReceiver(list.ground[i], ground_ids[i], towards_light, kGroundStencil, true, out);
  }
  // stencil values are 8 bits: walls beyond the 125th receive no shadows
  for (std::size_t i = 0; i < list.walls.size() && i < kMaxShadowedWalls; ++i) {
    addReceiver(list.walls[i], wall_ids[i], towards_light, wallStencil(static_cast<int>(i)), false, out);
  }

  std::vector<std::vector<std::uint32_t>>& lists = out.scratch_casters;
  if (lists.size() < 2 * out.receivers.size()) lists.resize(2 * out.receivers.size());
  for (auto& l : lists) l.clear();
  appendCasters(list.opaque, opaque_ids, false, meshes, towards_light, out);
  appendCasters(list.xray, xray_ids, false, meshes, towards_light, out);
  appendCasters(list.walls, wall_ids, true, meshes, towards_light, out);
  for (std::size_t k = 0; k < out.receivers.size(); ++k) {
    for (int open = 0; open < 2; ++open) {
      const std::vector<std::uint32_t>& l = lists[2 * k + static_cast<std::size_t>(open)];
      IndexRange& range = open ? out.receivers[k].open : out.receivers[k].closed;
      range.first = static_cast<std::uint32_t>(out.indices.size());
      range.count = static_cast<std::uint32_t>(l.size());
      out.indices.insert(out.indices.end(), l.begin(), l.end());
    }
  }
}

}  // namespace pushsim::engine
