#include "engine/render/mesh_data.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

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

MeshData unitBox() {
  MeshData mesh;
  // each face: outward normal axis `a` with sign, spanned by axes u and v so that u x v = n
  struct Face {
    int axis;
    float sign;
  };
  for (const Face face : {Face{0, 1.0f}, Face{0, -1.0f}, Face{1, 1.0f}, Face{1, -1.0f},
                          Face{2, 1.0f}, Face{2, -1.0f}}) {
    const int u_axis = (face.axis + 1) % 3;
    const int v_axis = (face.axis + 2) % 3;
    const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
    const float us[4] = {-0.5f, 0.5f, 0.5f, -0.5f};
    const float vs[4] = {-0.5f, -0.5f, 0.5f, 0.5f};
    for (int k = 0; k < 4; ++k) {
      MeshVertex vertex{};
      vertex.position[face.axis] = 0.5f * face.sign;
      // flipping u on the negative face keeps the winding counter-clockwise from outside
      vertex.position[u_axis] = us[k] * face.sign;
      vertex.position[v_axis] = vs[k];
      vertex.normal[face.axis] = face.sign;
      mesh.vertices.push_back(vertex);
    }
    addTriangle(mesh, first, first + 1, first + 2);
    addTriangle(mesh, first, first + 2, first + 3);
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

}  // namespace pushsim::engine
