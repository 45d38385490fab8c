#include "engine/render/frame_geometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace pushsim::engine {
namespace {

Eigen::Vector3f position(const WorldVertex& v) { return Eigen::Vector3f(v.position[0], v.position[1], v.position[2]); }
Eigen::Vector3f normal(const WorldVertex& v) { return Eigen::Vector3f(v.normal[0], v.normal[1], v.normal[2]); }

FrameView viewFrom(const Eigen::Vector3d& eye) {
  FrameView view;
  view.p_WEye = eye;
  view.focal_px = 360.0 / std::tan(20.0 * M_PI / 180.0);  // 720 px high, 40 degrees
  return view;
}

Scene bare() {
  Scene scene;
  scene.ground.reset();
  return scene;
}

TEST(FrameGeometry, VerticesAreTransformedToTheWorldWithInverseTransposeNormals) {
  Scene scene = bare();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, 0.3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.5, -0.3, 0.9);
  const Eigen::Vector3d size(0.1, 0.4, 2.0);
  scene.bodies.push_back(makeBox(size, X, Rgba{1.0f, 0.5f, 0.0f, 1.0f}));
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 1)), Eigen::Vector3d::UnitZ(), g);
  const MeshData box = unitBox();
  ASSERT_EQ(g.vertices.size(), box.vertices.size());
  // the box is closed: only the triangles facing the eye are kept, all of them
  // counter-clockwise from the eye
  const Eigen::Vector3f eye(3, 0, 1);
  int facing = 0;
  for (std::size_t t = 0; t < box.indices.size(); t += 3) {
    const Eigen::Vector3d a = X * Eigen::Vector3d(box.vertices[box.indices[t]].position[0] * size.x(), box.vertices[box.indices[t]].position[1] * size.y(), box.vertices[box.indices[t]].position[2] * size.z());
    const Eigen::Vector3d n = X.linear() * Eigen::Vector3d(box.vertices[box.indices[t]].normal[0], box.vertices[box.indices[t]].normal[1], box.vertices[box.indices[t]].normal[2]);
    if (n.dot(eye.cast<double>() - a) > 0.0) ++facing;
  }
  ASSERT_EQ(g.closed.count, 3u * facing);
  EXPECT_GE(facing, 2);
  EXPECT_LE(facing, 6);
  for (std::uint32_t k = 0; k < g.closed.count; k += 3) {
    const Eigen::Vector3f a = position(g.vertices[g.indices[k]]);
    const Eigen::Vector3f n = (position(g.vertices[g.indices[k + 1]]) - a).cross(position(g.vertices[g.indices[k + 2]]) - a);
    EXPECT_GT(n.dot(eye - a), 0.0f);
  }
  for (std::size_t i = 0; i < box.vertices.size(); ++i) {
    const MeshVertex& v = box.vertices[i];
    const Eigen::Vector3d p_L(v.position[0], v.position[1], v.position[2]);
    const Eigen::Vector3d n_L(v.normal[0], v.normal[1], v.normal[2]);
    EXPECT_LT((position(g.vertices[i]).cast<double>() - X * p_L.cwiseProduct(size)).norm(), 1e-5);
    // a box face's normal is the rotated axis, whatever the scale
    EXPECT_LT((normal(g.vertices[i]).cast<double>() - X.linear() * n_L).norm(), 1e-5);
  }
  EXPECT_EQ(g.vertices[0].color[0], 255);
  EXPECT_EQ(g.vertices[0].color[1], 128);
  EXPECT_EQ(g.vertices[0].params[2], 255);  // casts a shadow
}

TEST(FrameGeometry, RangesFollowEachOtherInDrawOrder) {
  Scene scene;  // with the default ground
  scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d::Zero(), Rgba{}));
  scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d::Zero(), Rgba{1, 1, 1, 0.5f}));
  scene.walls.push_back(makeBox(Eigen::Vector3d(2, 0.1, 2), Eigen::Isometry3d::Identity(), Rgba{}));
  scene.p_WCom = Eigen::Vector3d(0, 0, 0.8);
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 1)), Eigen::Vector3d::UnitZ(), g);
  const IndexRange order[] = {g.closed, g.open, g.xray, g.walls, g.ground, g.transparent};
  std::uint32_t next = 0;
  for (const IndexRange& r : order) {
    EXPECT_EQ(r.first, next);
    next = r.first + r.count;
  }
  // then the receivers' casters
  for (const ShadowReceiver& r : g.receivers) {
    EXPECT_EQ(r.closed.first, next);
    EXPECT_EQ(r.open.first, r.closed.first + r.closed.count);
    next = r.open.first + r.open.count;
  }
  EXPECT_EQ(next, g.indices.size());
  EXPECT_GT(g.closed.count, 0u);
  EXPECT_EQ(g.open.count, 0u);
  EXPECT_GT(g.xray.count, 0u);
  // receivers are split into a grid for the per-vertex fog
  const std::size_t receiver_indices = meshes.receiverMesh(static_cast<int>(PrimitiveMesh::Box)).indices.size();
  EXPECT_GT(receiver_indices, 36u);
  // seen from (3, 0, 1), one or more of a box's faces (1/6 of its grid each) face the eye
  EXPECT_EQ(g.walls.count % (receiver_indices / 6), 0u);
  EXPECT_GE(g.walls.count, receiver_indices / 6);
  EXPECT_LE(g.walls.count, receiver_indices / 2);
  ASSERT_EQ(g.wall_ranges.size(), 1u);
  EXPECT_EQ(g.wall_ranges[0].first, g.walls.first);
  EXPECT_EQ(g.wall_ranges[0].count, g.walls.count);
  EXPECT_EQ(g.ground.count % (receiver_indices / 6), 0u);
  EXPECT_GE(g.ground.count, receiver_indices / 6);
  EXPECT_GT(g.transparent.count, 0u);
  for (std::uint32_t i : g.indices) EXPECT_LT(i, g.vertices.size());
}

TEST(FrameGeometry, GroundAndWallFacesFacingTheLightReceiveShadows) {
  Scene scene;
  scene.ground = makeGround(0.05, 10.0, 0.5);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 1.05, 1.0);
  scene.walls.push_back(makeBox(Eigen::Vector3d(4, 0.1, 2), X, Rgba{}));
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  const Eigen::Vector3d towards_light = Eigen::Vector3d(0.0, -1.0, 1.0).normalized();
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 1)), towards_light, g);
  ASSERT_EQ(g.receivers.size(), 2u);
  const ShadowReceiver& ground = g.receivers[0];
  EXPECT_TRUE(ground.ground);
  EXPECT_EQ(ground.stencil, kGroundStencil);
  EXPECT_LT((ground.n_W - Eigen::Vector3f::UnitZ()).norm(), 1e-6f);
  EXPECT_NEAR(ground.d, 0.05f, 1e-6f);
  // the wall's face towards -y (towards the light) at y = 1.0: n = -y, n . p = -1
  const ShadowReceiver& wall = g.receivers[1];
  EXPECT_FALSE(wall.ground);
  EXPECT_EQ(wall.stencil, wallStencil(0));
  EXPECT_LT((wall.n_W + Eigen::Vector3f::UnitY()).norm(), 1e-6f);
  EXPECT_NEAR(wall.d, -1.0f, 1e-6f);
  // lit from behind the wall, its front face receives nothing
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 1)), Eigen::Vector3d(0.0, 1.0, 0.0), g);
  ASSERT_EQ(g.receivers.size(), 1u);
  EXPECT_LT((g.receivers[0].n_W - Eigen::Vector3f::UnitY()).norm(), 1e-6f);
}

TEST(FrameGeometry, GridCoordinatesAreMetricOnTheFace) {
  Scene scene;
  scene.ground = makeGround(0.0, 8.0, 0.5);
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 1)), Eigen::Vector3d::UnitZ(), g);
  float widest = 0.0f;
  for (std::uint32_t k = 0; k < g.ground.count; ++k) {
    const WorldVertex& v = g.vertices[g.indices[g.ground.first + k]];
    EXPECT_FLOAT_EQ(v.grid[2], 0.5f);
    if (v.normal[2] > 0.5f) {
      // on the top face the grid runs along world x and y, in metres
      EXPECT_NEAR(v.grid[0], v.position[0], 1e-5f);
      EXPECT_NEAR(v.grid[1], v.position[1], 1e-5f);
      widest = std::max(widest, std::abs(v.grid[0]));
    }
  }
  EXPECT_NEAR(widest, 4.0f, 1e-5f);
}

TEST(FrameGeometry, TranslucentShapesAreSortedBackToFront) {
  Scene scene = bare();
  for (double x : {1.0, 3.0, 2.0}) {
    scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d(x, 0, 0), Rgba{1, 1, 1, 0.5f}));
  }
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(-5, 0, 0)), Eigen::Vector3d::UnitZ(), g);
  // the spheres' triangles come far to near: x never grows along the index stream
  float previous = 1e9f;
  for (std::uint32_t k = 0; k < g.transparent.count; k += 3) {
    const float x = std::round(g.vertices[g.indices[g.transparent.first + k]].position[0]);
    EXPECT_LE(x, previous);
    previous = x;
  }
  EXPECT_EQ(std::round(g.vertices[g.indices[g.transparent.first]].position[0]), 3.0f);
  EXPECT_EQ(previous, 1.0f);
}

TEST(FrameGeometry, BadMeshLeavesTheStreamsAsTheyWere) {
  Scene scene = bare();
  scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d::Zero(), Rgba{}));
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 0)), Eigen::Vector3d::UnitZ(), g);
  const std::size_t vertices = g.vertices.size();
  scene.bodies.push_back(makeMesh("/nonexistent/arm.obj", Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), Rgba{}));
  buildDrawList(scene, list);
  EXPECT_THROW(buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 0)), Eigen::Vector3d::UnitZ(), g),
               std::runtime_error);
  EXPECT_EQ(g.vertices.size(), vertices);
}

TEST(FrameGeometry, MirroredShapesStayCounterClockwise) {
  DrawList list;
  DrawInstance mirrored;
  mirrored.primitive = PrimitiveMesh::Box;
  mirrored.M_WL = unitMeshMatrix(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.5, 0.5, 0.5), Eigen::Vector3d::Zero());
  list.opaque.push_back(mirrored);
  MeshLibrary meshes;
  FrameGeometry g;
  const Eigen::Vector3f eye(2.0f, 1.0f, 0.5f);
  buildFrameGeometry(list, meshes, viewFrom(eye.cast<double>()), Eigen::Vector3d::UnitZ(), g);
  ASSERT_GT(g.closed.count, 0u);
  for (std::uint32_t k = 0; k < g.closed.count; k += 3) {
    const Eigen::Vector3f a = position(g.vertices[g.indices[k]]);
    const Eigen::Vector3f n = (position(g.vertices[g.indices[k + 1]]) - a).cross(position(g.vertices[g.indices[k + 2]]) - a);
    EXPECT_GT(n.dot(eye - a), 0.0f);
    // and the vertex normals agree with the winding
    EXPECT_GT(n.dot(normal(g.vertices[g.indices[k]])), 0.0f);
  }
}

TEST(FrameGeometry, DegenerateShapesAreSkipped) {
  Scene scene = bare();
  scene.bodies.push_back(makeSphere(0.0, Eigen::Vector3d::Zero(), Rgba{}));
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(3, 0, 0)), Eigen::Vector3d::UnitZ(), g);
  EXPECT_TRUE(g.vertices.empty());
  EXPECT_TRUE(g.indices.empty());
}

TEST(FrameGeometry, RoundShapesGetFacetsByTheirSizeOnScreen) {
  Scene scene = bare();
  scene.bodies.push_back(makeSphere(0.05, Eigen::Vector3d(1.0, 0.0, 0.0), Rgba{}));   // near: ~50 px
  scene.bodies.push_back(makeSphere(0.05, Eigen::Vector3d(40.0, 0.0, 0.0), Rgba{}));  // far: ~2 px
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d::Zero()), Eigen::Vector3d::UnitZ(), g);
  const std::size_t near_vertices = meshes.mesh(static_cast<int>(PrimitiveMesh::Sphere), 50.0f).vertices.size();
  const std::size_t far_vertices = meshes.mesh(static_cast<int>(PrimitiveMesh::Sphere), 2.0f).vertices.size();
  EXPECT_GT(near_vertices, 4 * far_vertices);
  EXPECT_EQ(g.vertices.size(), near_vertices + far_vertices);
  // the first vertices belong to the near sphere
  EXPECT_NEAR(g.vertices[0].position[0], 1.0f, 0.06f);
  EXPECT_NEAR(g.vertices[near_vertices].position[0], 40.0f, 0.06f);
}

TEST(FrameGeometry, ReceiversGetOnlyCastersWhoseShadowCanReachThem) {
  Scene scene;
  scene.ground = makeGround(0.0, 20.0, 0.5);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 1.05, 1.0);
  scene.walls.push_back(makeBox(Eigen::Vector3d(2.0, 0.1, 2.0), X, Rgba{}));
  // light straight from -y and above at 45 degrees: shadows move +y and down equally
  const Eigen::Vector3d towards_light = Eigen::Vector3d(0.0, -1.0, 1.0).normalized();
  scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d(0.0, 0.5, 1.5), Rgba{}));   // shadow on the wall at z = 1
  scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d(0.0, -2.0, 0.5), Rgba{}));  // only the ground
  scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d(0.0, 0.5, 1.0), Rgba{}));   // casts none
  scene.bodies.back().casts_shadow = false;
  DrawList list;
  buildDrawList(scene, list);
  MeshLibrary meshes;
  FrameGeometry g;
  buildFrameGeometry(list, meshes, viewFrom(Eigen::Vector3d(0, -5, 2)), towards_light, g);
  ASSERT_EQ(g.receivers.size(), 2u);
  // casters keep only their triangles facing the light (scaling and moving keep the facing)
  auto facing_light = [&](const MeshData& mesh) {
    std::size_t n = 0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      const float* a = mesh.vertices[mesh.indices[t]].position;
      const float* b = mesh.vertices[mesh.indices[t + 1]].position;
      const float* c = mesh.vertices[mesh.indices[t + 2]].position;
      const Eigen::Vector3f pa(a[0], a[1], a[2]);
      const Eigen::Vector3f normal = (Eigen::Vector3f(b[0], b[1], b[2]) - pa).cross(Eigen::Vector3f(c[0], c[1], c[2]) - pa);
      if (normal.dot(towards_light.cast<float>()) > 0.0f) n += 3;
    }
    return n;
  };
  const std::size_t per_sphere = facing_light(meshes.shadowMesh(static_cast<int>(PrimitiveMesh::Sphere)));
  const std::size_t per_wall = facing_light(meshes.shadowMesh(static_cast<int>(PrimitiveMesh::Box)));
  EXPECT_EQ(per_wall, 12u);  // the wall's front and top
  // the ground: both casting spheres (their shadows are inside its 20 m) and the wall
  EXPECT_EQ(g.receivers[0].closed.count, 2 * per_sphere + per_wall);
  // the wall: the sphere in front of it only
  EXPECT_EQ(g.receivers[1].closed.count, per_sphere);
  EXPECT_EQ(g.receivers[1].open.count, 0u);
  // the caster copy lies where the sphere is
  const WorldVertex& v = g.vertices[g.indices[g.receivers[1].closed.first]];
  EXPECT_NEAR(v.position[1], 0.5f, 0.11f);
  EXPECT_NEAR(v.position[2], 1.5f, 0.11f);
}

}  // namespace
}  // namespace pushsim::engine
