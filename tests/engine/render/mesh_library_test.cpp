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
  EXPECT_FALSE(library.closed(id));  // a single triangle is no closed solid
  // the cache holds what was read: removing the file does not matter any more
  std::filesystem::remove(path);
  EXPECT_EQ(library.idFor(instance), id);
  EXPECT_THROW(library.idForPath(name + ".missing"), std::runtime_error);
  EXPECT_EQ(library.size(), kPrimitiveMeshCount + 1);
}

TEST(MeshLibrary, RoundPrimitivesHaveMoreFacetsWhenLarger) {
  MeshLibrary library;
  for (PrimitiveMesh p : {PrimitiveMesh::Sphere, PrimitiveMesh::Cylinder, PrimitiveMesh::Cone}) {
    const int id = static_cast<int>(p);
    EXPECT_TRUE(library.round(id));
    std::size_t previous = 0;
    for (float radius_px : {1.0f, 5.0f, 20.0f, 100.0f}) {
      const std::size_t n = library.mesh(id, radius_px).indices.size();
      EXPECT_GT(n, previous);
      previous = n;
    }
    // shadows use a coarse level
    EXPECT_LT(library.shadowMesh(id).indices.size(), library.mesh(id, 100.0f).indices.size());
  }
  EXPECT_FALSE(library.round(static_cast<int>(PrimitiveMesh::Box)));
  EXPECT_EQ(library.mesh(static_cast<int>(PrimitiveMesh::Box), 1.0f).indices.size(), 36u);
  // the unit sphere's bounds
  EXPECT_LT((library.boundsHalf(static_cast<int>(PrimitiveMesh::Sphere)) - Eigen::Vector3f::Ones()).norm(), 1e-6f);
  EXPECT_LT(library.boundsCentre(static_cast<int>(PrimitiveMesh::Sphere)).norm(), 1e-6f);
}

TEST(MeshLibrary, ClosedMeshFilesAreCulledAndGetCoarseShadows) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "library_sphere.obj";
  {
    // a fine, closed, outward sphere as an OBJ
    const MeshData sphere = unitSphere(80, 48);
    std::ofstream out(path);
    for (const MeshVertex& v : sphere.vertices) out << "v " << v.position[0] << ' ' << v.position[1] << ' ' << v.position[2] << '\n';
    for (std::size_t t = 0; t < sphere.indices.size(); t += 3) {
      out << "f " << sphere.indices[t] + 1 << ' ' << sphere.indices[t + 1] + 1 << ' ' << sphere.indices[t + 2] + 1 << '\n';
    }
  }
  MeshLibrary library;
  const int id = library.idForPath(path.string());
  EXPECT_TRUE(library.closed(id));
  EXPECT_LT(library.shadowMesh(id).indices.size(), library.mesh(id).indices.size() / 3);
  EXPECT_GT(library.shadowMesh(id).indices.size(), 3u * 50u);
}

TEST(MeshLibrary, ReceiversAreSplitIntoAGrid) {
  MeshLibrary library;
  const MeshData& box = library.receiverMesh(static_cast<int>(PrimitiveMesh::Box));
  const MeshData& quad = library.receiverMesh(static_cast<int>(PrimitiveMesh::Quad));
  EXPECT_EQ(box.indices.size(), 6 * quad.indices.size());
  EXPECT_GT(quad.indices.size(), 6u);
  for (const MeshVertex& v : quad.vertices) {
    EXPECT_FLOAT_EQ(v.position[2], 0.0f);
    EXPECT_FLOAT_EQ(v.normal[2], 1.0f);
  }
  for (std::uint32_t i : quad.indices) EXPECT_LT(i, quad.vertices.size());
  // other meshes are their own receiver mesh
  EXPECT_EQ(&library.receiverMesh(static_cast<int>(PrimitiveMesh::Sphere)),
            &library.mesh(static_cast<int>(PrimitiveMesh::Sphere)));
}

}  // namespace
}  // namespace pushsim::engine
