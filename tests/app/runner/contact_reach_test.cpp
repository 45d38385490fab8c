// The reach check of the wall's candidates, seen from the body where it is or, with
// world.contact_points.lookahead, where its velocity along the wall takes it.
#include "app/runner/contact_reach.hpp"

#include <gtest/gtest.h>

#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;

// the standing humanoid of walk_push_step.yaml, the wall's face at y = 0.6 m, one candidate at the
// shoulder's height beside it and one 0.8 m ahead of it
engine::Scenario besideTheWall(double lookahead) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/walk_push_step.yaml"));
  s.world.contact_points.clear();
  for (double x : {0.0, 0.8}) {
    engine::ContactPointDef c;
    c.p_W = Eigen::Vector3d(x, 0.6, 1.0);
    c.normal_W = -Eigen::Vector3d::UnitY();
    s.world.contact_points.push_back(c);
  }
  s.world.contact_reach_lookahead = lookahead;
  return s;
}

Eigen::VectorXd baseVelocity(const engine::Scenario& s, double vx_W) {
  // the start posture's base is upright, so the base frame's x is the world's
  Eigen::VectorXd v = Eigen::VectorXd::Zero(s.model->nv);
  v[0] = vx_W;
  return v;
}

TEST(ContactReach, WithoutLookaheadTheBodyIsWhereItIs) {
  const engine::Scenario s = besideTheWall(0.0);
  std::unique_ptr<ContactReach> reach = ContactReach::make(s);
  ASSERT_NE(reach, nullptr);
  reach->update(s.q0, baseVelocity(s, 0.8), 0.0);  // the velocity is not read
  EXPECT_EQ(reach->state().arm[0], ReachingArm::Left);
  EXPECT_EQ(reach->state().arm[1], ReachingArm::None) << "0.8 m ahead is out of the arm's reach";
}

TEST(ContactReach, ALookaheadChecksFromWhereTheWalkWillBe) {
  const engine::Scenario s = besideTheWall(1.0);
  std::unique_ptr<ContactReach> reach = ContactReach::make(s);
  ASSERT_NE(reach, nullptr);
  // 0.8 m/s along the wall for 1 s: the shoulder is beside the point ahead, and past the other
  reach->update(s.q0, baseVelocity(s, 0.8), 0.0);
  EXPECT_EQ(reach->state().arm[0], ReachingArm::None);
  EXPECT_EQ(reach->state().arm[1], ReachingArm::Left);
  // standing still, the lookahead changes nothing (a period later, so that it checks again)
  reach->update(s.q0, baseVelocity(s, 0.0), ContactReach::kPeriod);
  EXPECT_EQ(reach->state().arm[0], ReachingArm::Left);
  EXPECT_EQ(reach->state().arm[1], ReachingArm::None);
}

}  // namespace
}  // namespace pushsim::app
