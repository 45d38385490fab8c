#pragma once
// Triangle meshes on the CPU: the unit primitives the renderer instances, and the layout
// loaded mesh files are converted to. No GL here, so the geometry is testable on its own.
#include <cstdint>
#include <vector>

namespace pushsim::engine {

struct MeshVertex {
  float position[3];  ///< in the mesh frame [m] (unit primitives: scaled per instance)
  float normal[3];    ///< unit outward normal
};

/// An indexed triangle list, counter-clockwise when seen from outside.
struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  ///< three per triangle
};

/// The cube [-0.5, 0.5]^3 with flat faces (24 vertices, 12 triangles).
MeshData unitBox();
/// The unit sphere, `slices` around z and `stacks` from pole to pole. @pre slices>=3, stacks>=2
MeshData unitSphere(int slices = 24, int stacks = 16);
/// Radius 1, z in [-0.5, 0.5], smooth side and flat caps. @pre slices >= 3
MeshData unitCylinder(int slices = 24);
/// Base radius 1 at z = 0, apex at z = 1, with a flat base. @pre slices >= 3
MeshData unitCone(int slices = 24);
/// The square [-0.5, 0.5]^2 at z = 0 facing +z.
MeshData unitQuad();

}  // namespace pushsim::engine
