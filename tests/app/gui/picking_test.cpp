#include "app/gui/picking.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <random>

#include "app/runner/sim_loop.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;

Ray rayThrough(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return Ray(from, (to - from).normalized());
}

TEST(Picking, PixelRayPassesThroughTheProjectedPoint) {
  const engine::Camera cam = engine::orbitCamera(Eigen::Vector3d(0.1, -0.2, 0.8), -35.0, 14.0, 3.2, 40.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), 0.8 + u(rng));
    const auto px = engine::projectToPixel(cam, 1280, 720, p);
    ASSERT_TRUE(px.has_value());
    const Ray ray = mouseRay(cam, 1280, 720, px->x(), px->y());
    EXPECT_NEAR(ray.direction().norm(), 1.0, 1e-12);
    EXPECT_LT(ray.distance(p), 1e-9) << p.transpose();
  }
}

TEST(Picking, PrimitivesAreHitAtTheirClosedFormDistance) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
  X.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Ray along_x(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  // a box turned about z: the ray along the world x axis enters the face at x' = -0.1
  const auto tb = rayBox(along_x, X, Eigen::Vector3d(0.2, 0.4, 0.4));
  ASSERT_TRUE(tb);
  EXPECT_NEAR(*tb, 2.0 - 0.1 / std::cos(0.5), 1e-12);
  EXPECT_FALSE(rayBox(Ray(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::UnitX()), X,
                      Eigen::Vector3d(0.2, 0.4, 0.4)));
  // behind the eye is no hit
  EXPECT_FALSE(rayBox(Ray(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d::UnitX()), X,
                      Eigen::Vector3d(0.2, 0.2, 0.2)));

  const auto ts = raySphere(along_x, Eigen::Vector3d(2.0, 0.05, 0.0), 0.1);
  ASSERT_TRUE(ts);
  EXPECT_NEAR(*ts, 2.0 - std::sqrt(0.1 * 0.1 - 0.05 * 0.05), 1e-12);

  // a cylinder along world y: the side is hit; along its axis a cap is hit
  Eigen::Isometry3d C = Eigen::Isometry3d::Identity();
  C.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  C.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto side = rayCylinder(along_x, C, 0.05, 0.3);
  ASSERT_TRUE(side);
  EXPECT_NEAR(*side, 0.95, 1e-12);
  const auto cap = rayCylinder(Ray(Eigen::Vector3d(1.0, -2.0, 0.01), Eigen::Vector3d::UnitY()), C, 0.05, 0.3);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(*cap, 2.0 - 0.15, 1e-12);
  EXPECT_FALSE(rayCylinder(Ray(Eigen::Vector3d(1.0, -2.0, 0.06), Eigen::Vector3d::UnitY()), C, 0.05, 0.3));
  // beyond the caps the side does not count
  EXPECT_FALSE(rayCylinder(Ray(Eigen::Vector3d(0, 0.2, 0), Eigen::Vector3d::UnitX()), C, 0.05, 0.3));
}

TEST(Picking, TheStandingRobotIsPickedWhereTheRayMeetsIt) {
  const engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  const SimLoop loop(s);
  const control::Model& model = loop.model();
  std::vector<Eigen::Isometry3d> X_WB;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) X_WB.push_back(loop.world().bodyPose(static_cast<int>(b)));

  const int chest = model.frameIndex("chest");
  // the middle of the chest's collision box, 0.18 m above its frame
  const Eigen::Vector3d p_WChest =
      X_WB[model.frames[chest].body] * model.frames[chest].X_BF * Eigen::Vector3d(0, 0, 0.18);
  // from in front: the chest box is hit on its front face
  const auto hit = pickBody(model, X_WB, rayThrough(p_WChest + Eigen::Vector3d(3, 0, 0), p_WChest));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->link, "chest");
  EXPECT_GT(hit->p_W.x(), p_WChest.x());
  const Eigen::Isometry3d X_WL = X_WB[model.frames[chest].body] * model.frames[chest].X_BF;
  EXPECT_LT((X_WL * hit->p_L - hit->p_W).norm(), 1e-12);
  EXPECT_NEAR(hit->distance, (hit->p_W - (p_WChest + Eigen::Vector3d(3, 0, 0))).norm(), 1e-12);

  // looking down at the head from above hits the head first
  const int head = model.frameIndex("head");
  const Eigen::Vector3d p_WHead = X_WB[model.frames[head].body] * model.frames[head].X_BF.translation();
  const auto top = pickBody(model, X_WB, rayThrough(p_WHead + Eigen::Vector3d(0.001, 0, 3), p_WHead));
  ASSERT_TRUE(top);
  EXPECT_EQ(top->link, "head");
  // and beside the robot there is nothing
  EXPECT_FALSE(pickBody(model, X_WB, rayThrough(Eigen::Vector3d(3, 2, 1), Eigen::Vector3d(-3, 2, 1))));
}

}  // namespace
}  // namespace pushsim::app
