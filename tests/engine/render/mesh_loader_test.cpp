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

// a tetrahedron with a distinct extent along each axis: its bounding box shows any turn
constexpr float kExtent[3] = {0.1f, 0.2f, 0.4f};

std::string colladaTetrahedron(const std::string& up_axis, const std::string& positions) {
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "  <asset><unit name=\"meter\" meter=\"1\"/><up_axis>" + up_axis + "</up_axis></asset>\n"
         "  <library_geometries><geometry id=\"g\"><mesh>\n"
         "    <source id=\"p\"><float_array id=\"pa\" count=\"12\">" + positions + "</float_array>\n"
         "      <technique_common><accessor source=\"#pa\" count=\"4\" stride=\"3\">\n"
         "        <param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/>\n"
         "      </accessor></technique_common></source>\n"
         "    <vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
         "    <triangles count=\"4\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>\n"
         "      <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>\n"
         "  </mesh></geometry></library_geometries>\n"
         "  <library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">"
         "<instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes>\n"
         "  <scene><instance_visual_scene url=\"#s\"/></scene>\n"
         "</COLLADA>\n";
}

Eigen::Vector3f boxMin(const MeshData& mesh) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f);
  for (const MeshVertex& v : mesh.vertices) lo = lo.cwiseMin(Eigen::Vector3f(v.position[0], v.position[1], v.position[2]));
  return lo;
}

Eigen::Vector3f boxMax(const MeshData& mesh) {
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e9f);
  for (const MeshVertex& v : mesh.vertices) hi = hi.cwiseMax(Eigen::Vector3f(v.position[0], v.position[1], v.position[2]));
  return hi;
}

// issue 17: assimp turns Z_UP Collada files Y-up, which showed Collada meshes turned 90
// degrees about x against their URDF link frames
TEST(MeshLoader, ColladaBoundingBoxMatchesItsObjAndStlTwins) {
  const auto dir = tempDir();
  writeText(dir / "tet.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.2 0\nv 0 0 0.4\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  writeText(dir / "tet.stl",
            "solid t\n"
            "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 0.2 0\nvertex 0.1 0 0\nendloop\nendfacet\n"
            "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0 0.4\nendloop\nendfacet\n"
            "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 0.4\nvertex 0 0.2 0\nendloop\nendfacet\n"
            "facet normal 1 1 1\nouter loop\nvertex 0.1 0 0\nvertex 0 0.2 0\nvertex 0 0 0.4\nendloop\nendfacet\n"
            "endsolid t\n");
  // the same solid in a Z_UP file, and stood on its y axis in a Y_UP file (y up there is
  // z up in the URDF: (x, y, z) is written as (x, z, -y))
  writeText(dir / "tet_z_up.dae", colladaTetrahedron("Z_UP", "0 0 0 0.1 0 0 0 0.2 0 0 0 0.4"));
  writeText(dir / "tet_y_up.dae", colladaTetrahedron("Y_UP", "0 0 0 0.1 0 0 0 0 -0.2 0 0.4 0"));
  const MeshData obj = loadMeshFile(dir / "tet.obj");
  for (const char* name : {"tet.stl", "tet_z_up.dae", "tet_y_up.dae"}) {
    const MeshData mesh = loadMeshFile(dir / name);
    EXPECT_LT((boxMin(mesh) - boxMin(obj)).norm(), 1e-6f) << name;
    EXPECT_LT((boxMax(mesh) - boxMax(obj)).norm(), 1e-6f) << name;
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(boxMax(obj)[k] - boxMin(obj)[k], kExtent[k], 1e-6f);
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
