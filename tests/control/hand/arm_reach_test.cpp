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
    // both starts ran: with the stall exit off each spends the whole budget, with it on less
    ArmReachDef no_stall;
    no_stall.stall_iterations = no_stall.max_iterations + 1;
    const ArmReachResult full =
        solveArmReach(model, data, arm, no_stall, q0, shoulder + Eigen::Vector3d(-0.3 * arm.length, 0.0, -0.95 * arm.length));
    EXPECT_FALSE(full.reached);
    EXPECT_EQ(full.iterations, 2 * no_stall.max_iterations);
    EXPECT_LT(behind.iterations, full.iterations);
  }
}

// the solve for a caller that keeps data posed (the reach check's) gives the bits of the
// plain one: from random arm angles, with data posed at other arm angles, to random targets
// around the shoulder (reachable or not), and leaves data posed at its result
TEST(ArmReach, ThePosedSolveGivesThePlainSolvesBits) {
  const Model model = parseUrdfFile(humanoidUrdfPath());
  const Eigen::VectorXd q0 = loadHumanoidPostures(model).at("stand_centered").q;
  const Eigen::VectorXd lo = model.lowerLimits(), hi = model.upperLimits();
  const int j0 = model.nq - model.nj;
  Data plain(model), posed(model);
  const ArmReachDef def;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ArmChain arm = makeArmChain(model, "l_palm", "chest");
  forwardKinematics(model, plain, q0);
  const Eigen::Vector3d shoulder = plain.X_WB[static_cast<size_t>(arm.bodies.front())].translation();
  int reached = 0;
  for (int t = 0; t < 60; ++t) {
    Eigen::VectorXd q = q0, q_other = q0;
    for (int j : arm.joints) {
      q[j0 + j] = 0.5 * (lo[j] + hi[j]) + 0.5 * (hi[j] - lo[j]) * 0.9 * u(rng);
      q_other[j0 + j] = 0.5 * (lo[j] + hi[j]) + 0.5 * (hi[j] - lo[j]) * 0.9 * u(rng);
    }
    const Eigen::Vector3d target = shoulder + 0.7 * arm.length * Eigen::Vector3d(u(rng), u(rng), u(rng));
    forwardKinematics(model, posed, q_other);  // the arm elsewhere, the rest as at q
    const ArmReachResult a = solveArmReach(model, plain, arm, def, q, target);
    const ArmReachResult b = solveArmReachPosed(model, posed, arm, def, q, target);
    EXPECT_EQ(a.reached, b.reached) << t;
    EXPECT_EQ(a.residual, b.residual) << t;
    EXPECT_EQ(a.iterations, b.iterations) << t;
    EXPECT_EQ(a.q, b.q) << t;
    // the posed data is left at the result: the arm's bodies as the tree's pass there puts them
    Data fresh(model);
    forwardKinematics(model, fresh, b.q);
    for (int body = 1; body < fresh.nb; ++body) {
      EXPECT_EQ(fresh.X_WB[static_cast<size_t>(body)].matrix(), posed.X_WB[static_cast<size_t>(body)].matrix())
          << t << ", body " << body;
    }
    reached += a.reached ? 1 : 0;
  }
  EXPECT_GT(reached, 10);  // both kinds of outcome were compared
  EXPECT_LT(reached, 55);
}

// the stall exit changes no verdict: from the standing arm to a grid of targets around the
// shoulder, inside the arm's length, the solve reaches exactly the targets it reaches with the
// whole budget (and, where the first start reaches in both, the same angles), in fewer
// iterations overall
TEST(ArmReach, TheStallExitKeepsEveryVerdict) {
  const Model model = parseUrdfFile(humanoidUrdfPath());
  const Eigen::VectorXd q0 = loadHumanoidPostures(model).at("stand_centered").q;
  Data data(model);
  for (const char* hand : {"l_palm", "r_palm"}) {
    const ArmChain arm = makeArmChain(model, hand, "chest");
    forwardKinematics(model, data, q0);
    const Eigen::Vector3d shoulder = data.X_WB[static_cast<size_t>(arm.bodies.front())].translation();
    const ArmReachDef def;
    ArmReachDef no_stall;
    no_stall.stall_iterations = no_stall.max_iterations + 1;
    int targets = 0, reached = 0, same = 0;
    long it_stall = 0, it_full = 0;
    for (int a = 0; a < 7; ++a) {
      for (int b = 0; b < 7; ++b) {
        for (int c = 0; c < 7; ++c) {
          const Eigen::Vector3d d(-0.9 + 0.3 * a, -0.9 + 0.3 * b, -0.9 + 0.3 * c);
          if (d.norm() > 0.95) continue;
          ++targets;
          const Eigen::Vector3d target = shoulder + arm.length * d;
          const ArmReachResult x = solveArmReach(model, data, arm, def, q0, target);
          const ArmReachResult y = solveArmReach(model, data, arm, no_stall, q0, target);
          EXPECT_EQ(x.reached, y.reached) << hand << " target " << d.transpose();
          reached += y.reached ? 1 : 0;
          same += x.q == y.q ? 1 : 0;
          it_stall += x.iterations;
          it_full += y.iterations;
        }
      }
    }
    EXPECT_GT(reached, targets / 4) << hand;
    EXPECT_LT(reached, targets) << hand;  // some targets stall from both starts
    EXPECT_GE(same, reached) << hand;
    EXPECT_LT(it_stall, it_full) << hand;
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
  def = ArmReachDef{};
  def.stall_iterations = 0;
  try {
    validateArmReachDef(def);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stall_iterations"), std::string::npos);
  }
  def = ArmReachDef{};
  def.stall_progress = -1e-3;
  EXPECT_THROW(validateArmReachDef(def), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
