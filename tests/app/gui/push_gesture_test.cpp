#include "app/gui/push_gesture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace pushsim::app {
namespace {

// the camera on the robot's right (-y), level: screen right is world +x, screen up is +z and
// the viewing direction is +y
engine::Camera sideCamera() {
  return engine::orbitCamera(Eigen::Vector3d(0, 0, 1), -90.0, 0.0, 3.0, 40.0);
}

double metresPerPixel(double depth, double fovy_deg, int height) {
  return 2.0 * depth * std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0) / height;
}

TEST(PushGesture, DragsAimLikeASlingshotAtTheDrawnArrowScale) {
  const PushSettings settings;
  const engine::Camera cam = sideCamera();
  const Eigen::Vector3d anchor(0, 0, 1);
  // dragging 100 px to the right pushes towards -x, with the arrow length as the force
  const auto f = dragForce(cam, 720, anchor, Eigen::Vector2d(100, 0), false, settings);
  ASSERT_TRUE(f);
  const double expected = 100.0 * metresPerPixel(3.0, 40.0, 720) / settings.arrow_scale;
  EXPECT_NEAR(f->x(), -expected, 1e-9);
  EXPECT_NEAR(f->y(), 0.0, 1e-9);
  EXPECT_NEAR(f->z(), 0.0, 1e-9);
  // dragging down (towards the viewer) pushes away from the viewer, horizontally
  const auto away = dragForce(cam, 720, anchor, Eigen::Vector2d(0, 80), false, settings);
  ASSERT_TRUE(away);
  EXPECT_GT(away->y(), 0.0);
  EXPECT_NEAR(away->x(), 0.0, 1e-9);
  EXPECT_NEAR(away->z(), 0.0, 1e-9);
  // with shift, the same drag aims up instead
  const auto up = dragForce(cam, 720, anchor, Eigen::Vector2d(0, 80), true, settings);
  ASSERT_TRUE(up);
  EXPECT_GT(up->z(), 0.0);
  EXPECT_NEAR(up->y(), 0.0, 1e-9);
  // twice as far from the camera, the same drag is twice the force
  const auto far = dragForce(cam, 720, Eigen::Vector3d(0, 3, 1), Eigen::Vector2d(100, 0), false, settings);
  ASSERT_TRUE(far);
  EXPECT_NEAR(far->norm(), 2.0 * expected, 1e-9);
}

TEST(PushGesture, DeadZoneSaturationAndFixedForce) {
  PushSettings settings;
  const engine::Camera cam = sideCamera();
  const Eigen::Vector3d anchor(0, 0, 1);
  EXPECT_FALSE(dragForce(cam, 720, anchor, Eigen::Vector2d(3, 3), false, settings));
  settings.max_force = 50.0;
  EXPECT_NEAR(dragForce(cam, 720, anchor, Eigen::Vector2d(600, 0), false, settings)->norm(), 50.0, 1e-12);
  settings.force_from_drag = false;
  settings.force = 33.0;
  EXPECT_NEAR(dragForce(cam, 720, anchor, Eigen::Vector2d(10, 0), false, settings)->norm(), 33.0, 1e-12);
  // from straight above, horizontal aiming still works (screen up is the camera's heading)
  const engine::Camera top = engine::orbitCamera(Eigen::Vector3d(0, 0, 1), -90.0, 84.0, 3.0, 40.0);
  const auto f = dragForce(top, 720, anchor, Eigen::Vector2d(0, 50), false, settings);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->z(), 0.0, 1e-12);
  EXPECT_GT(f->y(), 0.0);
}

TEST(PushGesture, PresetsAndPushDefs) {
  EXPECT_EQ(presetDirection(PresetDirection::Front), Eigen::Vector3d::UnitX());
  EXPECT_EQ(presetDirection(PresetDirection::Back), -Eigen::Vector3d::UnitX());
  EXPECT_EQ(presetDirection(PresetDirection::Left), Eigen::Vector3d::UnitY());
  EXPECT_EQ(presetDirection(PresetDirection::Right), -Eigen::Vector3d::UnitY());
  const engine::PushDef p =
      makePush("gui1", "chest", Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(30, 40, 0), 1.5, 0.1);
  EXPECT_DOUBLE_EQ(p.force, 50.0);
  EXPECT_NEAR((p.direction_W - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 1e-16, 1e-15);
  EXPECT_EQ(p.profile, engine::PushProfileType::Constant);
  EXPECT_NO_THROW(engine::validatePushDef(p));
  EXPECT_NEAR(engine::totalImpulse(p).norm(), 5.0, 1e-12);
  EXPECT_THROW(makePush("bad", "chest", Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0, 0.1),
               std::invalid_argument);
}

TEST(PushGesture, StableUnitsSurviveNormalisationBitForBit) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  int moved = 0;
  for (int i = 0; i < 100000; ++i) {
    const Eigen::Vector3d d(g(rng), g(rng), g(rng));
    const Eigen::Vector3d u = stableUnit(d);
    ASSERT_EQ(u.normalized(), u) << d.transpose();
    EXPECT_LT((u - d.normalized()).norm(), 1e-15);
    moved += u != d.normalized();
  }
  EXPECT_GT(moved, 0);  // plain normalisation is not enough, or this test would be idle
  EXPECT_EQ(stableUnit(Eigen::Vector3d(0, 0, -3)), Eigen::Vector3d(0, 0, -1));
  EXPECT_THROW(stableUnit(Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::app
