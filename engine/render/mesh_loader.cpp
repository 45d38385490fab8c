#include "engine/render/mesh_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <stdexcept>
#include <system_error>

namespace pushsim::engine {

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
      mesh.vertices.push_back(MeshVertex{{p.x, p.y, p.z}, {n.x, n.y, n.z}});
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
