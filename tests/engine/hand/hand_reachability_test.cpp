// Reachability of the wall's contact points (engine/hand/hand_reachability): against a brute
// force over random arm angles, on the thesis-style grid beside the standing humanoid; the
// wall and the robot's own links as obstacles; the rest posture's touching pairs allowed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "control/model/kinematics.hpp"
#include "control/model/urdf_parser.hpp"
#include "engine/hand/hand_reachability.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::engine {
namespace {

using control::testing::humanoidUrdfPath;
using control::testing::loadHumanoidPostures;

struct Fixture {
  control::Model model = control::parseUrdfFile(humanoidUrdfPath());
  Eigen::VectorXd q0 = loadHumanoidPostures(model).at("stand_centered").q;
  WallDef wall;  // the default: face at y = 0.6 m, beside the left arm
  std::vector<ContactPointDef> grid() const {
    // scenarios/walk_push_step.yaml's grid: 5 along x in [-0.4, 0.4], 4 heights in [0.7, 1.3]
    std::vector<ContactPointDef> out;
    for (int i = 0; i < 5; ++i) {
      for (int k = 0; k < 4; ++k) {
        ContactPointDef c;
        c.p_W = Eigen::Vector3d(-0.4 + 0.2 * i, 0.6, 0.7 + 0.2 * k);
        c.normal_W = -Eigen::Vector3d::UnitY();
        out.push_back(c);
      }
    }
    return out;
  }
  HandReachability checker(const std::string& hand) const {
    return HandReachability(model, wall, control::makeArmChain(model, hand, "chest"), HandReachDef{}, q0);
  }
};

TEST(HandReachability, TheRestPostureIsFreeOfCollisions) {
  Fixture f;
  HandReachability left = f.checker("l_palm");
  EXPECT_EQ(left.collides(f.q0), ReachVerdict::Reachable);
}

// the brute force: palm positions of 30,000 random arm angles that touch nothing. A point judged
// reachable has such a sample near its pre-contact point; a point whose pre-contact point the
// IK cannot get to has none within 2 cm (the IK's 1 cm tolerance plus the samples' spacing)
TEST(HandReachability, AgreesWithABruteForceOverRandomArmAngles) {
  Fixture f;
  HandReachability left = f.checker("l_palm");
  const control::ArmChain& arm = left.arm();
  const std::vector<ContactPointDef> grid = f.grid();
  std::vector<Eigen::Vector3d> goals;
  for (const ContactPointDef& c : grid) goals.push_back(c.p_W + HandReachDef{}.standoff * c.normal_W);

  control::Data data(f.model);
  const Eigen::VectorXd lo = f.model.lowerLimits(), hi = f.model.upperLimits();
  const int j0 = f.model.nq - f.model.nj;
  std::mt19937 rng(11);
  std::vector<double> nearest_free(goals.size(), std::numeric_limits<double>::infinity());
  for (int t = 0; t < 30000; ++t) {
    Eigen::VectorXd q = f.q0;
    for (int j : arm.joints) q[j0 + j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    control::forwardKinematics(f.model, data, q);
    const Eigen::Vector3d p = control::framePlacement(f.model, data, arm.hand_frame).translation();
    bool near = false;
    for (const Eigen::Vector3d& g : goals) near |= (p - g).norm() < 0.10;
    if (!near || left.collides(q) != ReachVerdict::Reachable) continue;
    for (size_t i = 0; i < goals.size(); ++i) nearest_free[i] = std::min(nearest_free[i], (p - goals[i]).norm());
  }

  int reachable = 0, out_of_reach = 0;
  for (size_t i = 0; i < grid.size(); ++i) {
    const CandidateReach r = left.check(f.q0, grid[i]);
    SCOPED_TRACE(::testing::Message() << "point " << grid[i].p_W.transpose() << ": " << toString(r.verdict)
                                      << ", brute force " << nearest_free[i] << " m");
    if (r.verdict == ReachVerdict::Reachable) {
      ++reachable;
      EXPECT_LT(nearest_free[i], 0.035);
      EXPECT_EQ(left.collides(r.q_goal), ReachVerdict::Reachable);
      control::forwardKinematics(f.model, data, r.q_goal);
      EXPECT_LE((control::framePlacement(f.model, data, arm.hand_frame).translation() - goals[i]).norm(),
                HandReachDef{}.ik.tolerance + 1e-12);
    } else if (r.verdict == ReachVerdict::OutOfReach && !r.goal_reachable) {
      ++out_of_reach;
      EXPECT_GT(nearest_free[i], 0.02);
    }
  }
  // the grid spans 0.8 m by 0.6 m: the left arm gets to some of it, not to all
  EXPECT_GT(reachable, 2);
  EXPECT_GT(out_of_reach, 2);
}

// the right arm, reaching across for a point on the left wall, runs into the robot or out of
// its reach; a palm pushed into the wall is a wall collision
TEST(HandReachability, TheOtherArmAndTheWallAreObstacles) {
  Fixture f;
  HandReachability right = f.checker("r_palm");
  ContactPointDef c;
  c.p_W = Eigen::Vector3d(0.0, 0.6, 1.1);
  c.normal_W = -Eigen::Vector3d::UnitY();
  EXPECT_NE(right.check(f.q0, c).verdict, ReachVerdict::Reachable);

  HandReachability left = f.checker("l_palm");
  control::Data data(f.model);
  const control::ArmReachResult inside =
      control::solveArmReach(f.model, data, left.arm(), control::ArmReachDef{}, f.q0, Eigen::Vector3d(0.1, 0.65, 1.1));
  ASSERT_TRUE(inside.reached);
  EXPECT_EQ(left.collides(inside.q), ReachVerdict::WallCollision);
}

// the upper arm's cylinder ends inside the chest's box through the shapeless shoulder links: an
// adjacent pair, allowed in every posture (before, the arm held against the side and swung
// forward or back 0.6 rad counted as a self collision, and so did reaches from there)
TEST(HandReachability, TheUpperArmAndTheChestMeetAtTheShoulderInEveryPose) {
  Fixture f;
  f.wall.enabled = false;
  HandReachability left = f.checker("l_palm");
  const int fe = f.model.nq - f.model.nj + f.model.jointIndex("l_shoulder_fe");
  const int aa = f.model.nq - f.model.nj + f.model.jointIndex("l_shoulder_aa");
  const int elbow = f.model.nq - f.model.nj + f.model.jointIndex("l_elbow");
  for (double swing : {-0.8, -0.6, 0.6}) {
    Eigen::VectorXd q = f.q0;
    q[fe] = swing;
    q[aa] = -0.1;  // its lower limit: the upper arm against the chest's side
    q[elbow] = 0.0;
    EXPECT_EQ(left.collides(q), ReachVerdict::Reachable) << "swing " << swing << " rad";
  }
  // the forearm is no such neighbour: the arm hanging straight against the side puts it into
  // the hip, a collision still
  Eigen::VectorXd q = f.q0;
  q[fe] = 0.0;
  q[aa] = -0.1;
  q[elbow] = 0.0;
  EXPECT_EQ(left.collides(q), ReachVerdict::SelfCollision);
}

TEST(HandReachability, BadDefsNameTheirField) {
  HandReachDef def;
  def.path_samples = 0;
  try {
    validateHandReachDef(def);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("path_samples"), std::string::npos);
  }
  def = HandReachDef{};
  def.ik.damping = -1.0;
  EXPECT_THROW(validateHandReachDef(def), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
