#include "engine/render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushsim::engine {
namespace {

TEST(Camera, OrbitPlacesTheEyeAtDistanceWithYawAndPitch) {
  const Eigen::Vector3d target(1.0, 2.0, 0.5);
  const Camera c = orbitCamera(target, 90.0, 30.0, 2.0);
  EXPECT_NEAR((c.p_WEye - target).norm(), 2.0, 1e-12);
  // yaw 90: the eye is on +y of the target; pitch 30: 1 m above it at distance 2
  EXPECT_NEAR(c.p_WEye.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.p_WEye.y(), 2.0 + 2.0 * std::cos(M_PI / 6.0), 1e-12);
  EXPECT_NEAR(c.p_WEye.z(), 0.5 + 1.0, 1e-12);
  EXPECT_THROW(orbitCamera(target, 0.0, 90.0, 1.0), std::invalid_argument);
  EXPECT_THROW(orbitCamera(target, 0.0, 0.0, 0.0), std::invalid_argument);
}

TEST(Camera, ViewMatrixIsARigidTransformLookingDownMinusZ) {
  const Camera c = orbitCamera(Eigen::Vector3d(0.3, -0.2, 0.8), -35.0, 14.0, 3.2);
  const Eigen::Matrix4d view = viewMatrix(c);
  const Eigen::Matrix3d R = view.topLeftCorner<3, 3>();
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_LT((view * c.p_WEye.homogeneous()).head<3>().norm(), 1e-12);
  const Eigen::Vector3d target_C = (view * c.p_WTarget.homogeneous()).head<3>();
  EXPECT_NEAR(target_C.x(), 0.0, 1e-12);
  EXPECT_NEAR(target_C.y(), 0.0, 1e-12);
  EXPECT_NEAR(target_C.z(), -3.2, 1e-12);
  // world up stays up in the image
  const Eigen::Vector3d up_C = R * Eigen::Vector3d::UnitZ();
  EXPECT_GT(up_C.y(), 0.9);
}

TEST(Camera, ProjectionMapsTheTargetToTheImageCentreAndUpToTheTop) {
  const Camera c = orbitCamera(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0, 0.0, 3.0, 40.0);
  const auto centre = projectToPixel(c, 640, 480, c.p_WTarget);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 320.0, 1e-9);
  EXPECT_NEAR(centre->y(), 240.0, 1e-9);
  // a point at the top edge of the vertical field of view lands on row 0
  const double half = 3.0 * std::tan(20.0 * M_PI / 180.0);
  const auto top = projectToPixel(c, 640, 480, Eigen::Vector3d(0.0, 0.0, 1.0 + half));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->y(), 0.0, 1e-9);
  EXPECT_NEAR(top->x(), 320.0, 1e-9);
  // the eye faces -x (yaw 0 looks back at the robot from its front), so +y is image right
  const auto left_of_robot = projectToPixel(c, 640, 480, Eigen::Vector3d(0.0, 0.5, 1.0));
  EXPECT_GT(left_of_robot->x(), 320.0);
  EXPECT_FALSE(projectToPixel(c, 640, 480, Eigen::Vector3d(10.0, 0.0, 1.0)));  // behind the eye
}

TEST(Camera, PresetsLookFromTheirSides) {
  CameraPresetDef def;
  def.p_WTarget = Eigen::Vector3d(0.0, 0.0, 0.8);
  const Eigen::Vector3d com(0.5, -0.3, 0.78);
  def.preset = CameraPreset::Side;
  const Camera side = presetCamera(def, com);
  EXPECT_LT(side.p_WEye.y(), -2.0);
  EXPECT_NEAR(side.p_WEye.x(), 0.0, 1e-9);
  def.preset = CameraPreset::Front;
  const Camera front = presetCamera(def, com);
  EXPECT_GT(front.p_WEye.x(), 2.0);
  EXPECT_NEAR(front.p_WEye.y(), 0.0, 1e-9);
  def.preset = CameraPreset::FollowCom;
  const Camera follow = presetCamera(def, com);
  EXPECT_NEAR(follow.p_WTarget.x(), 0.5, 1e-12);
  EXPECT_NEAR(follow.p_WTarget.y(), -0.3, 1e-12);
  EXPECT_NEAR(follow.p_WTarget.z(), 0.8, 1e-12);
  // following keeps the same offset from the target wherever the CoM goes
  const Camera follow2 = presetCamera(def, com + Eigen::Vector3d(1.0, 1.0, 0.0));
  EXPECT_LT(((follow2.p_WEye - follow2.p_WTarget) - (follow.p_WEye - follow.p_WTarget)).norm(), 1e-12);
  def.preset = CameraPreset::Free;
  def.yaw_deg = 180.0;
  const Camera free = presetCamera(def, com);
  EXPECT_LT(free.p_WEye.x(), -2.0);
  EXPECT_EQ(free.p_WTarget, def.p_WTarget);
}

TEST(Camera, PixelRayIsTheInverseOfProjection) {
  const Camera c = orbitCamera(Eigen::Vector3d(0.2, -0.1, 0.8), -35.0, 14.0, 3.2);
  for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(640, 360), Eigen::Vector2d(10.5, 700.25), Eigen::Vector2d(1200, 33)}) {
    const Eigen::ParametrizedLine<double, 3> ray = pixelRay(c, 1280, 720, pixel.x(), pixel.y());
    EXPECT_LT((ray.origin() - c.p_WEye).norm(), 1e-12);
    EXPECT_NEAR(ray.direction().norm(), 1.0, 1e-12);
    for (double t : {0.5, 3.0, 20.0}) {
      const auto back = projectToPixel(c, 1280, 720, ray.pointAt(t));
      ASSERT_TRUE(back);
      EXPECT_LT((*back - pixel).norm(), 1e-6);
    }
  }
  // the centre ray points at the target
  const auto centre = pixelRay(c, 1280, 720, 640, 360);
  EXPECT_LT((centre.direction() - (c.p_WTarget - c.p_WEye).normalized()).norm(), 1e-9);
}

}  // namespace
}  // namespace pushsim::engine
