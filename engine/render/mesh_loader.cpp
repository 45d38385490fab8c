#include "engine/render/mesh_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>

namespace pushsim::engine {

namespace {

bool isCollada(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".dae";
}

}  // namespace

MeshData loadMeshFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("mesh file not found: '" + path.string() + "'");
  }
  Assimp::Importer importer;
  // pre-transforming flattens the node hierarchy, so one vertex array holds the whole file
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path.string(), flags);
  if (scene == nullptr) {
    throw std::runtime_error("cannot read mesh file '" + path.string() +
                             "': " + importer.GetErrorString());
  }
  // assimp turns every Collada file Y-up (a Z_UP file gets a -90 degree turn about x in its
  // root node, which pre-transforming bakes in). URDF meshes are z-up, and ROS viewers read a
  // Collada file's <up_axis> as the axis that becomes +z: so turn Y-up back into z-up,
  // (x, y, z) -> (x, -z, y), which restores a Z_UP file exactly and stands a Y_UP file up.
  const bool y_up = isCollada(path);
  MeshData mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if ((part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || !part->HasNormals()) continue;
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      aiVector3D n = part->mNormals[v];
      const float len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      if (len > 0.0f) n /= len;
      if (y_up) {
        mesh.vertices.push_back(MeshVertex{{p.x, -p.z, p.y}, {n.x, -n.z, n.y}});
      } else {
        mesh.vertices.push_back(MeshVertex{{p.x, p.y, p.z}, {n.x, n.y, n.z}});
      }
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (mesh.indices.empty()) {
    throw std::runtime_error("mesh file '" + path.string() + "' contains no triangles");
  }
  for (const MeshVertex& vertex : mesh.vertices) {
    for (float c : vertex.position) {
      if (!std::isfinite(c)) {
        throw std::runtime_error("mesh file '" + path.string() + "' has non-finite vertices");
      }
    }
  }
  return mesh;
}

}  // namespace pushsim::engine
