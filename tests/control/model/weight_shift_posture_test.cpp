#include "control/model/weight_shift_posture.hpp"

#include <gtest/gtest.h>

#include "control/model/configuration.hpp"
#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

struct Fixture {
  Model model = parseUrdfFile(testing::humanoidUrdfPath());
  Eigen::VectorXd q0 = testing::loadHumanoidPostures(model).at("stand_centered").q;
};

Eigen::Isometry3d soleAt(const Model& model, const Eigen::VectorXd& q, const char* sole) {
  Data data(model);
  forwardKinematics(model, data, q);
  return framePlacement(model, data, model.frameIndex(sole));
}

// the CoM over the left sole and the right sole 2 cm up: every condition of the posture holds,
// checked with forward kinematics and centerOfMass on the result
TEST(WeightShiftPosture, MovesTheCoMAndKeepsTheSolesTheBaseOrientationAndTheUpperBody) {
  const Fixture f;
  const Model& model = f.model;
  Data data(model);
  const Eigen::Vector3d c0 = centerOfMass(model, data, f.q0);
  const Eigen::Vector3d target = c0 + Eigen::Vector3d(0.0, 0.07, 0.0);
  const Eigen::Vector3d lift(0.0, 0.0, 0.02);
  const WeightShiftResult r = weightShiftPosture(model, f.q0, {"l_sole", "r_sole"},
                                                 {Eigen::Vector3d::Zero(), lift}, target);
  ASSERT_TRUE(r.converged) << r.residual;
  EXPECT_LT(r.iterations, 10);
  EXPECT_LT((centerOfMass(model, data, r.q) - target).norm(), 1e-9);
  const Eigen::Isometry3d L0 = soleAt(model, f.q0, "l_sole"), L = soleAt(model, r.q, "l_sole");
  const Eigen::Isometry3d R0 = soleAt(model, f.q0, "r_sole"), R = soleAt(model, r.q, "r_sole");
  EXPECT_LT((L.translation() - L0.translation()).norm(), 1e-9);
  EXPECT_LT((L.linear() - L0.linear()).norm(), 1e-9);
  EXPECT_LT((R.translation() - R0.translation() - lift).norm(), 1e-9);
  EXPECT_LT((R.linear() - R0.linear()).norm(), 1e-9);
  EXPECT_LT(baseQuaternion(r.q).angularDistance(baseQuaternion(f.q0)), 1e-9);
  double leg_change = 0.0;
  for (int j = 0; j < model.nj; ++j) {
    const std::string& name = model.joint_names[static_cast<size_t>(j)];
    const bool leg = name.find("hip") != std::string::npos || name.find("knee") != std::string::npos ||
                     name.find("ankle") != std::string::npos;
    if (leg) {
      leg_change += std::abs(r.q[7 + j] - f.q0[7 + j]);
    } else {
      EXPECT_NEAR(r.q[7 + j], f.q0[7 + j], 1e-12) << name;
    }
  }
  EXPECT_GT(leg_change, 0.1);
  // the base moved sideways, towards the left foot
  EXPECT_GT(r.q[1] - f.q0[1], 0.05);
}

// the chain of a sole is its leg: seven joints, from the ankle up to the hip
TEST(ModelChainJoints, ASolesChainIsItsLegFromTheFootInwards) {
  const Fixture f;
  const Model& model = f.model;
  const std::vector<int> leg = model.chainJoints(model.frameIndex("l_sole"));
  ASSERT_EQ(leg.size(), 7u);
  EXPECT_EQ(model.joint_names[static_cast<size_t>(leg.front())], "l_ankle_aa");
  EXPECT_EQ(model.joint_names[static_cast<size_t>(leg.back())], "l_hip_fe");
  for (const int j : leg) EXPECT_EQ(model.joint_names[static_cast<size_t>(j)].rfind("l_", 0), 0u);
  EXPECT_TRUE(model.chainJoints(model.frameIndex("pelvis")).empty());
  EXPECT_THROW(model.chainJoints(static_cast<int>(model.frames.size())), std::out_of_range);
}

TEST(WeightShiftPosture, ReportsAnUnreachableCoMAndRejectsBadInput) {
  const Fixture f;
  const Model& model = f.model;
  Data data(model);
  const Eigen::Vector3d c0 = centerOfMass(model, data, f.q0);
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  const WeightShiftResult far =
      weightShiftPosture(model, f.q0, {"l_sole", "r_sole"}, {z, z}, c0 + Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_FALSE(far.converged);
  EXPECT_GT(far.residual, 1e-3);
  EXPECT_THROW(weightShiftPosture(model, f.q0, {"l_sole", "no_sole"}, {z, z}, c0), std::invalid_argument);
  EXPECT_THROW(weightShiftPosture(model, f.q0, {"l_sole"}, {z, z}, c0), std::invalid_argument);
  EXPECT_THROW(weightShiftPosture(model, f.q0.head(10), {"l_sole"}, {z}, c0), std::invalid_argument);
  EXPECT_THROW(weightShiftPosture(model, f.q0, {"l_sole"}, {z},
                                  Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())),
               std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
