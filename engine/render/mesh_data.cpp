#include "engine/render/mesh_data.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <cstdint>
#include <unordered_map>

namespace pushsim::engine {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

std::uint32_t addVertex(MeshData& mesh, float px, float py, float pz, float nx, float ny,
                        float nz) {
  mesh.vertices.push_back(MeshVertex{{px, py, pz}, {nx, ny, nz}});
  return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

void addTriangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// a flat disc at height z facing +z (up = true) or -z, fanned around its centre
void addCap(MeshData& mesh, int slices, float z, bool up) {
  const float nz = up ? 1.0f : -1.0f;
  const std::uint32_t centre = addVertex(mesh, 0.0f, 0.0f, z, 0.0f, 0.0f, nz);
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int i = 0; i < slices; ++i) {
    const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(slices);
    addVertex(mesh, std::cos(a), std::sin(a), z, 0.0f, 0.0f, nz);
  }
  for (int i = 0; i < slices; ++i) {
    const std::uint32_t a = first + static_cast<std::uint32_t>(i);
    const std::uint32_t b = first + static_cast<std::uint32_t>((i + 1) % slices);
    if (up) {
      addTriangle(mesh, centre, a, b);
    } else {
      addTriangle(mesh, centre, b, a);
    }
  }
}

void requireAtLeast(int value, int minimum, const char* what) {
  if (value < minimum) {
    throw std::invalid_argument(std::string(what) + " must be >= " + std::to_string(minimum));
  }
}

}  // namespace

MeshData unitBox() { return unitBoxGrid(1); }

MeshData unitBoxGrid(int n) {
  requireAtLeast(n, 1, "unitBoxGrid: n");
  MeshData mesh;
  // each face: outward normal axis `a` with sign, spanned by axes u and v so that u x v = n
  struct Face {
    int axis;
    float sign;
  };
  const auto row = static_cast<std::uint32_t>(n + 1);
  for (const Face face : {Face{0, 1.0f}, Face{0, -1.0f}, Face{1, 1.0f}, Face{1, -1.0f},
                          Face{2, 1.0f}, Face{2, -1.0f}}) {
    const int u_axis = (face.axis + 1) % 3;
    const int v_axis = (face.axis + 2) % 3;
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        MeshVertex vertex{};
        vertex.position[face.axis] = 0.5f * face.sign;
        // flipping u on the negative face keeps the winding counter-clockwise from outside
        vertex.position[u_axis] = (static_cast<float>(i) / static_cast<float>(n) - 0.5f) * face.sign;
        vertex.position[v_axis] = static_cast<float>(j) / static_cast<float>(n) - 0.5f;
        vertex.normal[face.axis] = face.sign;
        mesh.vertices.push_back(vertex);
      }
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const std::uint32_t a = first + static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
        addTriangle(mesh, a, a + 1, a + row + 1);
        addTriangle(mesh, a, a + row + 1, a + row);
      }
    }
  }
  return mesh;
}

MeshData unitSphere(int slices, int stacks) {
  requireAtLeast(slices, 3, "unitSphere: slices");
  requireAtLeast(stacks, 2, "unitSphere: stacks");
  MeshData mesh;
  for (int j = 0; j <= stacks; ++j) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(j) /
                        static_cast<float>(stacks);
    const float z = std::cos(polar);
    const float r = std::sin(polar);
    for (int i = 0; i <= slices; ++i) {
      const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(slices);
      const float x = r * std::cos(a);
      const float y = r * std::sin(a);
      addVertex(mesh, x, y, z, x, y, z);
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
      const std::uint32_t b = a + row;
      // the pole rows would give zero-area triangles; skip them
      if (j != 0) addTriangle(mesh, a, b, a + 1);
      if (j != stacks - 1) addTriangle(mesh, a + 1, b, b + 1);
    }
  }
  return mesh;
}

MeshData unitCylinder(int slices) {
  requireAtLeast(slices, 3, "unitCylinder: slices");
  MeshData mesh;
  for (int i = 0; i <= slices; ++i) {
    const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(slices);
    const float c = std::cos(a);
    const float s = std::sin(a);
    addVertex(mesh, c, s, -0.5f, c, s, 0.0f);
    addVertex(mesh, c, s, 0.5f, c, s, 0.0f);
  }
  for (int i = 0; i < slices; ++i) {
    const auto k = static_cast<std::uint32_t>(2 * i);
    addTriangle(mesh, k, k + 2, k + 1);
    addTriangle(mesh, k + 1, k + 2, k + 3);
  }
  addCap(mesh, slices, 0.5f, true);
  addCap(mesh, slices, -0.5f, false);
  return mesh;
}

MeshData unitCone(int slices) {
  requireAtLeast(slices, 3, "unitCone: slices");
  MeshData mesh;
  // side normals tilt up by 45 degrees for a cone of base radius 1 and height 1
  const float inv_sqrt2 = 1.0f / std::numbers::sqrt2_v<float>;
  for (int i = 0; i <= slices; ++i) {
    const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(slices);
    const float c = std::cos(a);
    const float s = std::sin(a);
    const float mid = kTwoPi * (static_cast<float>(i) + 0.5f) / static_cast<float>(slices);
    addVertex(mesh, c, s, 0.0f, c * inv_sqrt2, s * inv_sqrt2, inv_sqrt2);
    // one apex per slice, with the slice's mid normal, so the shading stays smooth
    addVertex(mesh, 0.0f, 0.0f, 1.0f, std::cos(mid) * inv_sqrt2, std::sin(mid) * inv_sqrt2,
              inv_sqrt2);
  }
  for (int i = 0; i < slices; ++i) {
    const auto k = static_cast<std::uint32_t>(2 * i);
    addTriangle(mesh, k, k + 2, k + 1);
  }
  addCap(mesh, slices, 0.0f, false);
  return mesh;
}

MeshData unitQuad() {
  MeshData mesh;
  addVertex(mesh, -0.5f, -0.5f, 0.0f, 0.0f, 0.0f, 1.0f);
  addVertex(mesh, 0.5f, -0.5f, 0.0f, 0.0f, 0.0f, 1.0f);
  addVertex(mesh, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 1.0f);
  addVertex(mesh, -0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 1.0f);
  addTriangle(mesh, 0, 1, 2);
  addTriangle(mesh, 0, 2, 3);
  return mesh;
}

bool isClosedOutward(const MeshData& mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) return false;
  // vertices within a millionth of the mesh's size are one vertex of the surface (seams
  // of generated meshes differ in the last bits)
  float lo[3] = {1e30f, 1e30f, 1e30f};
  float hi[3] = {-1e30f, -1e30f, -1e30f};
  for (const MeshVertex& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], v.position[k]);
      hi[k] = std::max(hi[k], v.position[k]);
    }
  }
  const float extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30f});
  const double step = 1e-6 * extent;
  std::unordered_map<std::uint64_t, std::uint32_t> by_position;
  std::vector<std::uint32_t> weld(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    std::uint64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      const auto q = static_cast<std::int64_t>(std::llround((mesh.vertices[i].position[k] - lo[k]) / step));
      key = key * 2097143u + static_cast<std::uint64_t>(q);
    }
    weld[i] = by_position.emplace(key, static_cast<std::uint32_t>(i)).first->second;
  }
  std::unordered_map<std::uint64_t, int> edges;
  double volume6 = 0.0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t v[3] = {weld[mesh.indices[t]], weld[mesh.indices[t + 1]], weld[mesh.indices[t + 2]]};
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = v[k];
      const std::uint64_t b = v[(k + 1) % 3];
      if (a == b) return false;
      // +1 for a -> b, -1 for b -> a, keyed by the unordered pair
      const std::uint64_t key = a < b ? (a << 32) | b : (b << 32) | a;
      edges[key] += a < b ? 1 : -1;
    }
    const float* p0 = mesh.vertices[mesh.indices[t]].position;
    const float* p1 = mesh.vertices[mesh.indices[t + 1]].position;
    const float* p2 = mesh.vertices[mesh.indices[t + 2]].position;
    // signed volume of the tetrahedron (origin, p0, p1, p2), times 6
    volume6 += static_cast<double>(p0[0]) * (static_cast<double>(p1[1]) * p2[2] - static_cast<double>(p1[2]) * p2[1]) -
               static_cast<double>(p0[1]) * (static_cast<double>(p1[0]) * p2[2] - static_cast<double>(p1[2]) * p2[0]) +
               static_cast<double>(p0[2]) * (static_cast<double>(p1[0]) * p2[1] - static_cast<double>(p1[1]) * p2[0]);
  }
  for (const auto& [key, balance] : edges) {
    if (balance != 0) return false;
  }
  return volume6 > 0.0;
}

MeshData simplifyByClustering(const MeshData& mesh, float cell) {
  if (!(cell > 0.0f)) throw std::invalid_argument("simplifyByClustering: cell must be > 0");
  // cell key -> index of the merged vertex; sums of positions and normals per cell
  struct Cluster {
    float p[3] = {0, 0, 0};
    float n[3] = {0, 0, 0};
    int count = 0;
  };
  auto key = [cell](const float* p) {
    const auto q = [cell](float v) { return static_cast<std::int64_t>(std::floor(v / cell)) & 0x1fffff; };
    return (q(p[0]) << 42) | (q(p[1]) << 21) | q(p[2]);
  };
  std::unordered_map<std::int64_t, std::uint32_t> index_of;
  std::vector<Cluster> clusters;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const MeshVertex& v = mesh.vertices[i];
    const auto [it, added] = index_of.emplace(key(v.position), static_cast<std::uint32_t>(clusters.size()));
    if (added) clusters.emplace_back();
    Cluster& c = clusters[it->second];
    for (int k = 0; k < 3; ++k) {
      c.p[k] += v.position[k];
      c.n[k] += v.normal[k];
    }
    ++c.count;
    remap[i] = it->second;
  }
  MeshData out;
  out.vertices.reserve(clusters.size());
  for (const Cluster& c : clusters) {
    MeshVertex v{};
    const float length = std::sqrt(c.n[0] * c.n[0] + c.n[1] * c.n[1] + c.n[2] * c.n[2]);
    for (int k = 0; k < 3; ++k) {
      v.position[k] = c.p[k] / static_cast<float>(c.count);
      v.normal[k] = length > 0.0f ? c.n[k] / length : (k == 2 ? 1.0f : 0.0f);
    }
    out.vertices.push_back(v);
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = remap[mesh.indices[t]];
    const std::uint32_t b = remap[mesh.indices[t + 1]];
    const std::uint32_t c = remap[mesh.indices[t + 2]];
    if (a == b || b == c || c == a) continue;
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  return out;
}

}  // namespace pushsim::engine
