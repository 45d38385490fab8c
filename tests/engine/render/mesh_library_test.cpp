#include "engine/render/mesh_library.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace pushsim::engine {
namespace {

TEST(MeshLibrary, PrimitivesComeFirstInTheirEnumOrder) {
  MeshLibrary library;
  EXPECT_EQ(library.size(), kPrimitiveMeshCount);
  DrawInstance sphere;
  sphere.primitive = PrimitiveMesh::Sphere;
  EXPECT_EQ(library.idFor(sphere), static_cast<int>(PrimitiveMesh::Sphere));
  EXPECT_EQ(library.mesh(static_cast<int>(PrimitiveMesh::Box)).vertices.size(), 24u);
  EXPECT_TRUE(library.closed(static_cast<int>(PrimitiveMesh::Box)));
  EXPECT_FALSE(library.closed(static_cast<int>(PrimitiveMesh::Quad)));
}

TEST(MeshLibrary, MeshFilesAreLoadedOnceAndCachedByPath) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "library_tri.obj";
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  }
  MeshLibrary library;
  const std::string name = path.string();
  DrawInstance instance;
  instance.mesh_path = &name;
  const int id = library.idFor(instance);
  EXPECT_EQ(id, kPrimitiveMeshCount);
  EXPECT_EQ(library.idFor(instance), id);
  EXPECT_EQ(library.idForPath(name), id);
  EXPECT_EQ(library.size(), kPrimitiveMeshCount + 1);
  EXPECT_EQ(library.mesh(id).indices.size(), 3u);
  EXPECT_FALSE(library.closed(id));
  // the cache holds what was read: removing the file does not matter any more
  std::filesystem::remove(path);
  EXPECT_EQ(library.idFor(instance), id);
  EXPECT_THROW(library.idForPath(name + ".missing"), std::runtime_error);
  EXPECT_EQ(library.size(), kPrimitiveMeshCount + 1);
}

}  // namespace
}  // namespace pushsim::engine
