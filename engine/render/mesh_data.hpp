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
/// unitBox() with each face split into n x n squares, so that values computed per vertex
/// (the receivers' fog) follow the distance across a large ground. @pre n >= 1
MeshData unitBoxGrid(int n);
/// The unit sphere, `slices` around z and `stacks` from pole to pole. @pre slices>=3, stacks>=2
MeshData unitSphere(int slices = 24, int stacks = 16);
/// Radius 1, z in [-0.5, 0.5], smooth side and flat caps. @pre slices >= 3
MeshData unitCylinder(int slices = 24);
/// Base radius 1 at z = 0, apex at z = 1, with a flat base. @pre slices >= 3
MeshData unitCone(int slices = 24);
/// The square [-0.5, 0.5]^2 at z = 0 facing +z.
MeshData unitQuad();

/// Whether `mesh` is a closed surface wound counter-clockwise seen from outside: every
/// edge (vertices compared by position) is used once in each direction, and the enclosed
/// volume is positive. Such meshes can have their back faces culled.
bool isClosedOutward(const MeshData& mesh);

/// A coarser copy of `mesh` for shadow casting: vertices are merged per cubic cell of side
/// `cell` [m] (at their mean), and triangles that collapse are dropped. Surviving
/// triangles keep their winding. @pre cell > 0
MeshData simplifyByClustering(const MeshData& mesh, float cell);

}  // namespace pushsim::engine
