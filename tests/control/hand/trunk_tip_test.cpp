// The trunk's tip towards the wall (control/hand/trunk_tip): its rate against the frame
// velocity of the full velocity pass, and against sin(angle) differenced along random motions;
// the signs and the upright zero.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/hand/trunk_tip.hpp"
#include "control/model/configuration.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/urdf_parser.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

using testing::humanoidUrdfPath;
using testing::loadHumanoidPostures;

struct Fixture {
  Model model = parseUrdfFile(humanoidUrdfPath());
  Data data{model};
  Eigen::VectorXd q0 = loadHumanoidPostures(model).at("stand_centered").q;
  int chest = model.findFrame("chest");
  Eigen::Vector3d n = -Eigen::Vector3d::UnitY();  // the scenarios' wall at +y, its normal out of it

  TrunkTip at(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& normal) {
    forwardKinematics(model, data, q);
    return trunkTip(model, data, chest, v, normal);
  }
};

Eigen::VectorXd randomPose(const Model& model, const Eigen::VectorXd& q0, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q = q0;
  const Eigen::Quaterniond r = Eigen::Quaterniond(Eigen::AngleAxisd(0.4 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()));
  const Eigen::Quaterniond b = r * baseQuaternion(q0);
  q.segment<4>(3) << b.x(), b.y(), b.z(), b.w();
  for (int j = 0; j < model.nj; ++j) q[model.nq - model.nj + j] += 0.3 * u(rng);
  return q;
}

TEST(TrunkTip, TheRateIsTheChestsAngularVelocityAboutTheWallsTangent) {
  Fixture f;
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int t = 0; t < 20; ++t) {
    const Eigen::VectorXd q = randomPose(f.model, f.q0, rng);
    Eigen::VectorXd v(f.model.nv);
    for (int k = 0; k < f.model.nv; ++k) v[k] = g(rng);
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), 0.3 * g(rng));
    const TrunkTip tip = f.at(q, v, n);
    // the full velocity pass
    forwardKinematics(f.model, f.data, q, v);
    const Eigen::Vector3d w = frameVelocity(f.model, f.data, f.chest, ReferenceFrame::LocalWorldAligned).tail<3>();
    const Eigen::Vector3d n_xy = Eigen::Vector3d(n.x(), n.y(), 0.0).normalized();
    const Eigen::Vector3d z_chest = framePlacement(f.model, f.data, f.chest).linear().col(2);
    EXPECT_NEAR(tip.rate, w.dot(n_xy.cross(z_chest)), 1e-12) << t;
  }
}

TEST(TrunkTip, TheRateIsTheLeansSineDifferenced) {
  Fixture f;
  std::mt19937 rng(6);
  std::normal_distribution<double> g(0.0, 1.0);
  const double dt = 1e-6;
  for (int t = 0; t < 20; ++t) {
    const Eigen::VectorXd q = randomPose(f.model, f.q0, rng);
    Eigen::VectorXd v(f.model.nv);
    for (int k = 0; k < f.model.nv; ++k) v[k] = 0.5 * g(rng);
    const TrunkTip tip = f.at(q, v, f.n);
    const double ahead = std::sin(f.at(integrate(f.model, q, v, dt), v, f.n).angle);
    const double behind = std::sin(f.at(integrate(f.model, q, v, -dt), v, f.n).angle);
    EXPECT_NEAR((ahead - behind) / (2.0 * dt), tip.rate, 1e-6 * (1.0 + std::abs(tip.rate))) << t;
  }
}

TEST(TrunkTip, UprightIsZeroAndLeaningTowardsTheWallIsPositive) {
  Fixture f;
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(f.model.nv);
  const TrunkTip upright = f.at(f.q0, v0, f.n);
  EXPECT_NEAR(upright.angle, 0.0, 0.02);  // the standing posture's chest is upright
  EXPECT_EQ(upright.rate, 0.0);
  // the whole robot turned 0.2 rad about n x z = -x: its top towards +y, the wall
  Eigen::VectorXd q = f.q0;
  const Eigen::Quaterniond b = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, -Eigen::Vector3d::UnitX())) * baseQuaternion(f.q0);
  q.segment<4>(3) << b.x(), b.y(), b.z(), b.w();
  EXPECT_NEAR(f.at(q, v0, f.n).angle - upright.angle, 0.2, 0.02);
  EXPECT_NEAR(f.at(q, v0, -f.n).angle - upright.angle, -0.2, 0.02);  // a wall on the other side
  // turning the same way: a positive rate; the base's angular velocity is in its own axes
  Eigen::VectorXd v = v0;
  v.segment<3>(3) = baseQuaternion(q).conjugate() * (-1.5 * Eigen::Vector3d::UnitX());
  const TrunkTip turning = f.at(q, v, f.n);
  EXPECT_NEAR(turning.rate, 1.5 * std::cos(turning.angle), 0.01);  // d/dt sin(angle)
  // a floor's normal has no tip
  const TrunkTip floor = f.at(q, v, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(floor.rate, 0.0);
  EXPECT_EQ(floor.angle, 0.0);
}

}  // namespace
}  // namespace pushsim::control
