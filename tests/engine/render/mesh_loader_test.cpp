#include "engine/render/mesh_loader.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>

namespace pushsim::engine {
namespace {

std::filesystem::path tempDir() {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mesh_loader_test";
  std::filesystem::create_directories(dir);
  return dir;
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

TEST(MeshLoader, ReadsAnObjQuadAsTwoTrianglesWithNormals) {
  const auto path = tempDir() / "quad.obj";
  writeText(path, "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const MeshData mesh = loadMeshFile(path);
  EXPECT_EQ(mesh.indices.size(), 6u);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  for (const MeshVertex& v : mesh.vertices) {
    // computed normals of a counter-clockwise face in the xy plane point along +z
    EXPECT_NEAR(v.normal[2], 1.0f, 1e-6f);
    EXPECT_GE(v.position[0], 0.0f);
    EXPECT_LE(v.position[0], 2.0f);
  }
}

TEST(MeshLoader, ReadsAnAsciiStlKeepingItsFacets) {
  const auto path = tempDir() / "tri.stl";
  writeText(path,
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
            "endloop\nendfacet\nfacet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\n"
            "vertex 1 0 0\nendloop\nendfacet\nendsolid t\n");
  const MeshData mesh = loadMeshFile(path);
  ASSERT_EQ(mesh.indices.size(), 6u);
  // the facets have different normals, so their shared vertices stay apart
  EXPECT_EQ(mesh.vertices.size(), 6u);
  const MeshVertex& first = mesh.vertices[mesh.indices[0]];
  EXPECT_NEAR(first.normal[2], 1.0f, 1e-6f);
}

TEST(MeshLoader, MissingFileIsAnErrorNamingIt) {
  const auto path = tempDir() / "no_such_mesh.stl";
  try {
    loadMeshFile(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(MeshLoader, UnreadableFileIsAnErrorNamingIt) {
  const auto path = tempDir() / "garbage.obj";
  writeText(path, "this is not a mesh\n\x01\x02\x03");
  try {
    loadMeshFile(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  const auto dir = tempDir() / "a_folder.stl";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(loadMeshFile(dir), std::runtime_error);
}

}  // namespace
}  // namespace pushsim::engine
