#include "engine/render/draw_list.hpp"

#include <gtest/gtest.h>

namespace pushsim::engine {
namespace {

Eigen::Vector3d centre(const DrawInstance& d) { return d.M_WL.col(3).cast<double>(); }
Eigen::Vector3d scale(const DrawInstance& d) { return d.M_WL.leftCols<3>().colwise().norm().transpose().cast<double>(); }
Eigen::Vector3d axisZ(const DrawInstance& d) { return d.M_WL.col(2).cast<double>().normalized(); }

Scene emptyScene() {
  Scene scene;
  scene.ground.reset();
  return scene;
}

TEST(DrawList, BoxMatrixIsPoseTimesSize) {
  Scene scene = emptyScene();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  scene.bodies.push_back(makeBox(Eigen::Vector3d(0.2, 0.4, 0.6), X, Rgba{}));
  DrawList list;
  buildDrawList(scene, list);
  ASSERT_EQ(list.opaque.size(), 1u);
  const Eigen::Vector3d unit_corner(0.5, 0.5, 0.5);
  const Eigen::Vector3d drawn = list.opaque[0].M_WL.cast<double>() * unit_corner.homogeneous();
  EXPECT_LT((drawn - X * Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-6);
}

TEST(DrawList, CapsuleIsACylinderBetweenTwoSpheres) {
  Scene scene = emptyScene();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.bodies.push_back(makeCapsule(0.05, 0.3, X, Rgba{}));
  DrawList list;
  buildDrawList(scene, list);
  ASSERT_EQ(list.opaque.size(), 3u);
  EXPECT_EQ(list.opaque[0].primitive, PrimitiveMesh::Cylinder);
  EXPECT_LT((scale(list.opaque[0]) - Eigen::Vector3d(0.05, 0.05, 0.3)).norm(), 1e-6);
  // the capsule axis is the rotated z, i.e. world x; the caps sit at its ends
  EXPECT_EQ(list.opaque[1].primitive, PrimitiveMesh::Sphere);
  EXPECT_LT((centre(list.opaque[1]) - Eigen::Vector3d(-0.15, 0, 0)).norm(), 1e-6);
  EXPECT_LT((centre(list.opaque[2]) - Eigen::Vector3d(0.15, 0, 0)).norm(), 1e-6);
  EXPECT_LT((scale(list.opaque[2]) - Eigen::Vector3d::Constant(0.05)).norm(), 1e-6);
}

TEST(DrawList, PushArrowEndsAtTheBodyWithLengthProportionalToForce) {
  Scene scene = emptyScene();
  scene.style.push_arrow_scale = 0.004;
  SceneArrow push;
  push.p_W = Eigen::Vector3d(0.0, 0.1, 1.0);
  push.f_W = Eigen::Vector3d(0.0, 150.0, 0.0);
  push.label = formatForce(150.0);
  scene.push_arrows.push_back(push);
  DrawList list;
  buildDrawList(scene, list);
  ASSERT_EQ(list.xray.size(), 2u);
  const DrawInstance& shaft = list.xray[0];
  const DrawInstance& head = list.xray[1];
  ASSERT_EQ(shaft.primitive, PrimitiveMesh::Cylinder);
  ASSERT_EQ(head.primitive, PrimitiveMesh::Cone);
  // the cone's apex (unit z = 1) is the application point; shaft + head = 150 N * 4 mm/N
  const Eigen::Vector3d apex = head.M_WL.cast<double>() * Eigen::Vector4d(0, 0, 1, 1);
  EXPECT_LT((apex - push.p_W).norm(), 1e-6);
  const Eigen::Vector3d tail = centre(shaft) - 0.5 * scale(shaft).z() * axisZ(shaft);
  EXPECT_NEAR((apex - tail).norm(), 0.6, 1e-6);
  EXPECT_LT((axisZ(shaft) - Eigen::Vector3d::UnitY()).norm(), 1e-6);
  ASSERT_EQ(list.labels.size(), 1u);
  EXPECT_EQ(list.labels[0].text, "150 N");
  EXPECT_LT((list.labels[0].p_W - tail).norm(), 1e-6);
}

TEST(DrawList, ContactArrowStartsAtTheContactAndZeroForcesAreSkipped) {
  Scene scene = emptyScene();
  scene.style.contact_arrow_scale = 0.001;
  SceneArrow contact;
  contact.p_W = Eigen::Vector3d(0.0, 0.1, 0.0);
  contact.f_W = Eigen::Vector3d(0.0, 0.0, 300.0);
  scene.contact_arrows.push_back(contact);
  scene.contact_arrows.push_back(SceneArrow{});  // no force: nothing drawn
  DrawList list;
  buildDrawList(scene, list);
  ASSERT_EQ(list.xray.size(), 2u);
  const Eigen::Vector3d apex = list.xray[1].M_WL.cast<double>() * Eigen::Vector4d(0, 0, 1, 1);
  EXPECT_LT((apex - Eigen::Vector3d(0.0, 0.1, 0.3)).norm(), 1e-6);
  EXPECT_TRUE(list.labels.empty());
}

TEST(DrawList, CandidatesAreSpheresColouredByState) {
  Scene scene = emptyScene();
  for (CandidateState s : {CandidateState::Available, CandidateState::Reachable,
                           CandidateState::Chosen, CandidateState::InContact}) {
    SceneCandidate c;
    c.state = s;
    scene.candidates.push_back(c);
  }
  DrawList list;
  buildDrawList(scene, list);
  ASSERT_EQ(list.opaque.size(), 4u);
  const Rgba expected[4] = {scene.style.available, scene.style.reachable, scene.style.chosen,
                            scene.style.in_contact};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(list.opaque[i].primitive, PrimitiveMesh::Sphere);
    EXPECT_FLOAT_EQ(list.opaque[i].color.r, expected[i].r);
    EXPECT_FLOAT_EQ(list.opaque[i].color.g, expected[i].g);
    EXPECT_FLOAT_EQ(list.opaque[i].color.b, expected[i].b);
    EXPECT_NEAR(scale(list.opaque[i]).x(), scene.style.candidate_radius, 1e-7);
  }
  // the four states are told apart by colour
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double d = std::abs(expected[i].r - expected[j].r) + std::abs(expected[i].g - expected[j].g) +
                       std::abs(expected[i].b - expected[j].b);
      EXPECT_GT(d, 0.3) << i << " vs " << j;
    }
  }
}

TEST(DrawList, SupportPolygonIsAClosedLoopOnTheGround) {
  Scene scene = emptyScene();
  scene.ground_z = 0.05;
  scene.support_polygon_W = {{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.3, 0}, {0, 0.3, 0}};
  DrawList list;
  buildDrawList(scene, list);
  int segments = 0;
  int joints = 0;
  double perimeter = 0.0;
  for (const DrawInstance& d : list.xray) {
    EXPECT_GT(centre(d).z(), scene.ground_z);
    EXPECT_LT(centre(d).z(), scene.ground_z + 0.02);
    if (d.primitive == PrimitiveMesh::Cylinder) {
      ++segments;
      perimeter += scale(d).z();
    } else if (d.primitive == PrimitiveMesh::Sphere) {
      ++joints;
    }
  }
  EXPECT_EQ(segments, 4);
  EXPECT_EQ(joints, 4);
  // the joints may be left out when tiny on screen; the segments never
  for (const DrawInstance& d : list.xray) {
    EXPECT_EQ(d.min_radius_px > 0.0f, d.primitive == PrimitiveMesh::Sphere);
  }
  EXPECT_NEAR(perimeter, 1.0, 1e-6);
}

TEST(DrawList, ComIsMarkedWithItsGroundProjection) {
  Scene scene = emptyScene();
  scene.p_WCom = Eigen::Vector3d(0.1, 0.2, 0.78);
  DrawList list;
  buildDrawList(scene, list);
  // sphere, plumb line, disc
  ASSERT_EQ(list.xray.size(), 3u);
  EXPECT_LT((centre(list.xray[0]) - *scene.p_WCom).norm(), 1e-6);
  EXPECT_NEAR(scale(list.xray[1]).z(), 0.78, 1e-6);
  EXPECT_NEAR(centre(list.xray[2]).x(), 0.1, 1e-6);
  EXPECT_NEAR(centre(list.xray[2]).y(), 0.2, 1e-6);
  EXPECT_LT(centre(list.xray[2]).z(), 0.01);
}

TEST(DrawList, TranslucentGeometryAndFootstepFillsGoToTheBlendedPass) {
  Scene scene = emptyScene();
  scene.bodies.push_back(makeSphere(0.1, Eigen::Vector3d::Zero(), Rgba{1, 0, 0, 0.5f}));
  SceneFootstep step;
  scene.footsteps.push_back(step);
  DrawList list;
  buildDrawList(scene, list);
  EXPECT_EQ(list.transparent.size(), 2u);
  EXPECT_TRUE(list.opaque.empty());
  EXPECT_EQ(list.xray.size(), 4u);  // the outline
}

TEST(DrawList, GroundReceivesButDoesNotCastShadows) {
  Scene scene;
  DrawList list;
  buildDrawList(scene, list);
  ASSERT_EQ(list.ground.size(), 1u);
  EXPECT_FALSE(list.ground[0].casts_shadow);
  EXPECT_GT(list.ground[0].grid_cell, 0.0f);
  // its top face is z = 0
  const Eigen::Vector3d top = list.ground[0].M_WL.cast<double>() * Eigen::Vector4d(0, 0, 0.5, 1);
  EXPECT_NEAR(top.z(), 0.0, 1e-6);
}

}  // namespace
}  // namespace pushsim::engine
