#include "engine/render/mesh_data.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <tuple>

namespace pushsim::engine {
namespace {

Eigen::Vector3d position(const MeshData& m, std::uint32_t i) {
  const float* p = m.vertices[i].position;
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

Eigen::Vector3d normal(const MeshData& m, std::uint32_t i) {
  const float* n = m.vertices[i].normal;
  return Eigen::Vector3d(n[0], n[1], n[2]);
}

// for a convex solid around `centre`: unit normals, every triangle wound counter-clockwise
// from outside (its geometric normal points away from the centre and agrees with the
// vertex normals), and the surface closed (every edge, by position, has two triangles)
void expectClosedOutwardConvex(const MeshData& m, const Eigen::Vector3d& centre) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (const MeshVertex& v : m.vertices) {
    EXPECT_NEAR(Eigen::Vector3d(v.normal[0], v.normal[1], v.normal[2]).norm(), 1.0, 1e-6);
  }
  using Key = std::tuple<long, long, long>;
  auto key = [&](std::uint32_t i) {
    const Eigen::Vector3d p = position(m, i) * 1e5;
    return Key{std::lround(p.x()), std::lround(p.y()), std::lround(p.z())};
  };
  std::map<std::pair<Key, Key>, int> directed_edges;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Eigen::Vector3d n = (position(m, b) - position(m, a)).cross(position(m, c) - position(m, a));
    ASSERT_GT(n.norm(), 1e-9) << "degenerate triangle " << t / 3;
    const Eigen::Vector3d mid = (position(m, a) + position(m, b) + position(m, c)) / 3.0;
    EXPECT_GT(n.dot(mid - centre), 0.0) << "triangle " << t / 3 << " faces inwards";
    for (std::uint32_t v : {a, b, c}) EXPECT_GT(n.dot(normal(m, v)), 0.0);
    ++directed_edges[{key(a), key(b)}];
    ++directed_edges[{key(b), key(c)}];
    ++directed_edges[{key(c), key(a)}];
  }
  // closed and consistently wound: each directed edge once, and its reverse once
  for (const auto& [edge, count] : directed_edges) {
    EXPECT_EQ(count, 1);
    const auto reverse = directed_edges.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != directed_edges.end() && reverse->second == 1);
  }
}

TEST(MeshData, UnitBoxIsTheClosedCubeOfSideOne) {
  const MeshData box = unitBox();
  EXPECT_EQ(box.vertices.size(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  for (const MeshVertex& v : box.vertices) {
    for (float c : v.position) EXPECT_FLOAT_EQ(std::abs(c), 0.5f);
  }
  expectClosedOutwardConvex(box, Eigen::Vector3d::Zero());
}

TEST(MeshData, UnitBoxGridSplitsEveryFace) {
  const MeshData grid = unitBoxGrid(4);
  EXPECT_EQ(grid.vertices.size(), 6u * 25u);
  EXPECT_EQ(grid.indices.size(), 6u * 16u * 6u);
  for (const MeshVertex& v : grid.vertices) {
    EXPECT_FLOAT_EQ(std::max({std::abs(v.position[0]), std::abs(v.position[1]), std::abs(v.position[2])}), 0.5f);
  }
  expectClosedOutwardConvex(grid, Eigen::Vector3d::Zero());
  EXPECT_EQ(unitBoxGrid(1).indices, unitBox().indices);
  EXPECT_THROW(unitBoxGrid(0), std::invalid_argument);
}

TEST(MeshData, ClosedOutwardMeshesAreRecognised) {
  EXPECT_TRUE(isClosedOutward(unitBox()));
  EXPECT_TRUE(isClosedOutward(unitSphere(12, 8)));
  EXPECT_TRUE(isClosedOutward(unitCylinder(10)));
  EXPECT_TRUE(isClosedOutward(unitCone(10)));
  EXPECT_FALSE(isClosedOutward(unitQuad()));  // open
  MeshData inside_out = unitBox();
  for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
  EXPECT_FALSE(isClosedOutward(inside_out));  // closed, but wound inwards
  MeshData flipped_face = unitBox();
  std::swap(flipped_face.indices[1], flipped_face.indices[2]);
  EXPECT_FALSE(isClosedOutward(flipped_face));  // one triangle wound the other way
  MeshData holed = unitBox();
  holed.indices.resize(holed.indices.size() - 3);
  EXPECT_FALSE(isClosedOutward(holed));
}

TEST(MeshData, UnitSphereVerticesLieOnTheUnitSphere) {
  const MeshData sphere = unitSphere(12, 8);
  for (const MeshVertex& v : sphere.vertices) {
    EXPECT_NEAR(Eigen::Vector3d(v.position[0], v.position[1], v.position[2]).norm(), 1.0, 1e-6);
  }
  // two pole fans of 12 plus 6 bands of 24
  EXPECT_EQ(sphere.indices.size() / 3, 2u * 12u + 6u * 24u);
  expectClosedOutwardConvex(sphere, Eigen::Vector3d::Zero());
  EXPECT_THROW(unitSphere(2, 8), std::invalid_argument);
}

TEST(MeshData, UnitCylinderHasRadiusOneAndUnitLength) {
  const MeshData cylinder = unitCylinder(16);
  for (const MeshVertex& v : cylinder.vertices) {
    const double r = std::hypot(v.position[0], v.position[1]);
    EXPECT_TRUE(std::abs(r - 1.0) < 1e-6 || r < 1e-9);
    EXPECT_FLOAT_EQ(std::abs(v.position[2]), 0.5f);
  }
  expectClosedOutwardConvex(cylinder, Eigen::Vector3d::Zero());
}

TEST(MeshData, UnitConeStandsOnItsBaseWithApexAtOne) {
  const MeshData cone = unitCone(16);
  double top = 0.0;
  for (const MeshVertex& v : cone.vertices) top = std::max(top, static_cast<double>(v.position[2]));
  EXPECT_DOUBLE_EQ(top, 1.0);
  // the cone's centroid is at a quarter of its height
  expectClosedOutwardConvex(cone, Eigen::Vector3d(0.0, 0.0, 0.25));
}

TEST(MeshData, UnitQuadFacesUp) {
  const MeshData quad = unitQuad();
  ASSERT_EQ(quad.indices.size(), 6u);
  for (std::size_t t = 0; t < 6; t += 3) {
    const Eigen::Vector3d n = (position(quad, quad.indices[t + 1]) - position(quad, quad.indices[t]))
                                  .cross(position(quad, quad.indices[t + 2]) - position(quad, quad.indices[t]));
    EXPECT_GT(n.z(), 0.0);
  }
}

TEST(MeshData, ClusteringKeepsTheShapeWithFewerTriangles) {
  const MeshData fine = unitSphere(48, 32);
  const MeshData coarse = simplifyByClustering(fine, 0.25f);
  EXPECT_LT(coarse.indices.size(), fine.indices.size() / 4);
  EXPECT_GT(coarse.indices.size(), 3u * 20u);
  // merged vertices stay near the surface: within a cell's diagonal of the unit sphere
  for (const MeshVertex& v : coarse.vertices) {
    const double r = Eigen::Vector3d(v.position[0], v.position[1], v.position[2]).norm();
    EXPECT_NEAR(r, 1.0, 0.25 * std::sqrt(3.0));
  }
  // surviving triangles keep facing outwards
  int outward = 0;
  for (std::size_t t = 0; t < coarse.indices.size(); t += 3) {
    const Eigen::Vector3d n = (position(coarse, coarse.indices[t + 1]) - position(coarse, coarse.indices[t]))
                                  .cross(position(coarse, coarse.indices[t + 2]) - position(coarse, coarse.indices[t]));
    const Eigen::Vector3d mid = (position(coarse, coarse.indices[t]) + position(coarse, coarse.indices[t + 1]) +
                                 position(coarse, coarse.indices[t + 2])) / 3.0;
    if (n.dot(mid) > 0.0) ++outward;
  }
  EXPECT_EQ(outward, static_cast<int>(coarse.indices.size() / 3));
  for (std::uint32_t i : coarse.indices) EXPECT_LT(i, coarse.vertices.size());
  EXPECT_THROW(simplifyByClustering(fine, 0.0f), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
