#include "app/gui/view_camera.hpp"

#include <gtest/gtest.h>

namespace pushsim::app {
namespace {

void expectSameCamera(const engine::Camera& a, const engine::Camera& b) {
  EXPECT_LT((a.p_WEye - b.p_WEye).norm(), 1e-12);
  EXPECT_LT((a.p_WTarget - b.p_WTarget).norm(), 1e-12);
  EXPECT_EQ(a.fovy_deg, b.fovy_deg);
}

TEST(ViewCamera, PresetsGiveTheVideoCameras) {
  const Eigen::Vector3d com(0.3, -0.1, 0.8);
  for (const engine::CameraPreset p : {engine::CameraPreset::Side, engine::CameraPreset::Front,
                                       engine::CameraPreset::FollowCom, engine::CameraPreset::Free}) {
    engine::CameraPresetDef def;
    def.preset = p;
    def.yaw_deg = -60.0;
    def.pitch_deg = 20.0;
    def.distance = 2.5;
    def.fovy_deg = 45.0;
    expectSameCamera(toCamera(viewFromPreset(def), com), engine::presetCamera(def, com));
  }
}

TEST(ViewCamera, OrbitPanAndZoomStayInRange) {
  ViewCamera v;
  orbitView(v, 0.0, 1e4);
  EXPECT_DOUBLE_EQ(v.pitch_deg, 85.0);
  orbitView(v, 0.0, -1e5);
  EXPECT_DOUBLE_EQ(v.pitch_deg, -85.0);
  orbitView(v, 1200.0, 0.0);  // 360 degrees: the same heading
  EXPECT_NEAR(v.yaw_deg, -35.0, 1e-9);
  zoomView(v, 1.0);
  EXPECT_NEAR(v.distance, 3.2 * 0.9, 1e-12);
  zoomView(v, 1e3);
  EXPECT_DOUBLE_EQ(v.distance, 0.3);
  zoomView(v, -1e3);
  EXPECT_DOUBLE_EQ(v.distance, 40.0);
}

TEST(ViewCamera, PanningMovesTheSceneWithTheMouse) {
  ViewCamera v;
  v.follow_com = true;
  const Eigen::Vector3d com(0.2, 0.1, 0.8);
  const engine::Camera before = toCamera(v, com);
  // a world point at the target's depth moves on screen as far as the mouse did
  const Eigen::Vector3d p = before.p_WTarget;
  panView(v, com, 40.0, -25.0, 720);
  EXPECT_FALSE(v.follow_com);
  const engine::Camera after = toCamera(v, com);
  const auto p0 = engine::projectToPixel(before, 1280, 720, p);
  const auto p1 = engine::projectToPixel(after, 1280, 720, p);
  ASSERT_TRUE(p0 && p1);
  EXPECT_NEAR(p1->x() - p0->x(), 40.0, 1e-6);
  EXPECT_NEAR(p1->y() - p0->y(), -25.0, 1e-6);
}

}  // namespace
}  // namespace pushsim::app
