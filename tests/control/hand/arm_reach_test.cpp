// The arm's position IK (control/hand/arm_reach): the chain between the trunk and the palm,
// targets that are the palm's own position at random arm angles (so reachable by
// construction), a target out of any arm's length, and the joints it must not move.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "control/hand/arm_reach.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/urdf_parser.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

using testing::humanoidUrdfPath;
using testing::loadHumanoidPostures;

TEST(ArmReach, TheArmIsTheChainBetweenTheTrunkAndThePalm) {
  const Model model = parseUrdfFile(humanoidUrdfPath());
  const ArmChain arm = makeArmChain(model, "l_palm", "chest");
  ASSERT_EQ(arm.joints.size(), 7u);  // shoulder fe, aa, rot, elbow, wrist rot, fe, aa
  EXPECT_EQ(model.joint_names[static_cast<size_t>(arm.joints.front())], "l_shoulder_fe");
  EXPECT_EQ(model.joint_names[static_cast<size_t>(arm.joints.back())], "l_wrist_aa");
  EXPECT_EQ(arm.bodies.size(), arm.joints.size());
  for (const auto& [hand, trunk, what] : {std::tuple{"l_plam", "chest", "l_plam"}, {"l_palm", "torso", "torso"},
                                         {"chest", "l_palm", "not outwards"}}) {
    try {
      makeArmChain(model, hand, trunk);
      ADD_FAILURE() << hand << " / " << trunk;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

// every target is the palm at random arm angles: the IK, started from the standing arm, gets
// there (to its tolerance) for nearly all, moving only the arm and within the joint limits
TEST(ArmReach, ReachesThePalmPositionsOfRandomArmAngles) {
  const Model model = parseUrdfFile(humanoidUrdfPath());
  const Eigen::VectorXd q0 = loadHumanoidPostures(model).at("stand_centered").q;
  const Eigen::VectorXd lo = model.lowerLimits(), hi = model.upperLimits();
  const int j0 = model.nq - model.nj;
  Data data(model);
  const ArmReachDef def;
  std::mt19937 rng(7);
  for (const char* hand : {"l_palm", "r_palm"}) {
    const ArmChain arm = makeArmChain(model, hand, "chest");
    int reached = 0;
    const int trials = 40;
    for (int t = 0; t < trials; ++t) {
      Eigen::VectorXd q = q0;
      for (int j : arm.joints) {
        // the middle half of each joint's range: a pose the arm can come back from
        const double mid = 0.5 * (lo[j] + hi[j]), half = 0.25 * (hi[j] - lo[j]);
        q[j0 + j] = std::uniform_real_distribution<double>(mid - half, mid + half)(rng);
      }
      forwardKinematics(model, data, q);
      const Eigen::Vector3d target = framePlacement(model, data, arm.hand_frame).translation();
      const ArmReachResult r = solveArmReach(model, data, arm, def, q0, target);
      reached += r.reached ? 1 : 0;
      if (r.reached) {
        EXPECT_LE(r.residual, def.tolerance);
      }
      for (int j = 0; j < model.nj; ++j) {
        const bool in_arm = std::find(arm.joints.begin(), arm.joints.end(), j) != arm.joints.end();
        if (!in_arm) {
          EXPECT_EQ(r.q[j0 + j], q0[j0 + j]) << model.joint_names[static_cast<size_t>(j)];
        } else {
          EXPECT_GE(r.q[j0 + j], lo[j] - 1e-12);
          EXPECT_LE(r.q[j0 + j], hi[j] + 1e-12);
        }
      }
      EXPECT_EQ(r.q.head(7), q0.head(7));  // the base holds still
    }
    EXPECT_GE(reached, trials * 9 / 10) << hand;
  }
}

TEST(ArmReach, APointBeyondTheArmsLengthIsNotReached) {
  const Model model = parseUrdfFile(humanoidUrdfPath());
  const Eigen::VectorXd q0 = loadHumanoidPostures(model).at("stand_centered").q;
  Data data(model);
  const ArmChain arm = makeArmChain(model, "l_palm", "chest");
  forwardKinematics(model, data, q0);
  const Eigen::Vector3d shoulder = data.X_WB[static_cast<size_t>(arm.bodies.front())].translation();
  const ArmReachResult r = solveArmReach(model, data, arm, ArmReachDef{}, q0, shoulder + Eigen::Vector3d(0.0, 1.5, 0.0));
  EXPECT_FALSE(r.reached);
  EXPECT_GT(r.residual, 0.8);  // the arm is about 0.6 m long
  EXPECT_EQ(r.iterations, 0);  // beyond the arm's length: no iteration at all
  EXPECT_GT(arm.length, 0.4);
  EXPECT_LT(arm.length, 1.0);
  // just inside the length but behind the back: the IK tries from both starts
  const ArmReachResult behind =
      solveArmReach(model, data, arm, ArmReachDef{}, q0, shoulder + Eigen::Vector3d(-0.3 * arm.length, 0.0, -0.95 * arm.length));
  if (!behind.reached) {
    EXPECT_EQ(behind.iterations, 2 * ArmReachDef{}.max_iterations);
  }
}

TEST(ArmReach, BadDefsNameTheirField) {
  ArmReachDef def;
  def.tolerance = 0.0;
  EXPECT_THROW(validateArmReachDef(def), std::invalid_argument);
  def = ArmReachDef{};
  def.max_iterations = 0;
  try {
    validateArmReachDef(def);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_iterations"), std::string::npos);
  }
}

}  // namespace
}  // namespace pushsim::control
