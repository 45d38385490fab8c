#pragma once
// Mesh files (OBJ, STL and the other formats assimp reads) to MeshData, without GL, so a
// scenario loader can validate its meshes before any context exists.
#include <filesystem>

#include "engine/render/mesh_data.hpp"

namespace pushsim::engine {

/// Reads every triangle of the file into one mesh in the file's own frame and units; a
/// Collada file's <up_axis> becomes +z (as ROS viewers read it), so that a Z_UP file keeps
/// its coordinates and every mesh is in the URDF link frame.
/// Node transforms are applied; materials are ignored (the Scene gives colours).
/// Missing normals are computed (smooth); STL facet normals are kept.
/// @throws std::runtime_error naming the file if it is missing, unreadable or has no triangles.
MeshData loadMeshFile(const std::filesystem::path& path);

}  // namespace pushsim::engine
