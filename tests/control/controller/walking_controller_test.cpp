// walking_lqr's wiring: what it refuses, the gain set it selects for the contact state, what it
// publishes, and live tuning that keeps the walk's state.
#include "control/controller/walking_controller.hpp"

#include <gtest/gtest.h>

#include <string>

#include "control/controller/controller_registry.hpp"
#include "engine/scenario/controller_context.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::control {
namespace {

const engine::Scenario& walkInPlace() {
  static const engine::Scenario s =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/walk_in_place.yaml"));
  return s;
}

Sensors standingSensors(const engine::Scenario& s, double t, double f_left, double f_right) {
  Sensors in;
  in.t = t;
  in.q = s.q0;
  in.v = Eigen::VectorXd::Zero(s.model->nv);
  in.left_foot_normal_force = f_left;
  in.right_foot_normal_force = f_right;
  return in;
}

TEST(WalkingController, RefusesAPostureOnOneFoot) {
  ControllerContext ctx = engine::controllerContext(walkInPlace());
  ctx.right_support = false;
  EXPECT_THROW(WalkingController(ctx, walkInPlace().controller.params), std::invalid_argument);
}

TEST(WalkingController, RefusesAnEvenPoseCount) {
  ParamValues p = walkInPlace().controller.params;
  p["poses_per_contact"] = Eigen::VectorXd::Constant(1, 2.0);
  try {
    WalkingController c(engine::controllerContext(walkInPlace()), p);
    FAIL() << "accepted poses_per_contact 2";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("poses_per_contact"), std::string::npos) << e.what();
  }
}

// before the walk it stands on the double-support set nearest its posture; at the planned
// single support it lifts the right foot (walk_in_place starts with it) and takes a
// left-stance set; the plan view and the gains in use say so
TEST(WalkingController, SelectsTheGainSetOfTheContactStateAndPublishesThePlan) {
  const engine::Scenario& s = walkInPlace();
  WalkingController c(engine::controllerContext(s), s.controller.params);
  Command cmd;
  cmd.tau.resize(s.model->nj);
  const double w = 0.5 * 613.0;
  c.step(standingSensors(s, 0.0, w, w), cmd);
  const GainLibrary& lib = *c.design().library;
  ASSERT_EQ(lib.sets.size(), 9u);  // 3 contact states x poses_per_contact 3
  EXPECT_EQ(lib.sets[static_cast<size_t>(c.gainSet())].support, SupportState::Double);
  const GainsInUse in_use = c.gainsInUse();
  ASSERT_NE(in_use.K, nullptr);
  EXPECT_EQ(in_use.K, &lib.sets[static_cast<size_t>(c.gainSet())].gains->K);
  EXPECT_EQ(std::string(in_use.label), lib.sets[static_cast<size_t>(c.gainSet())].label);
  const WalkingPlanView* view = c.walkingPlan();
  ASSERT_NE(view, nullptr);
  EXPECT_EQ(view->footsteps.size(), 2 + s.walking_plan->steps.size());
  EXPECT_FALSE(view->swinging);

  // the first single support of the plan
  const GaitTimeline& timeline = c.timeline();
  double t_single = -1.0;
  Side swing = Side::Left;
  for (const GaitPhase& p : timeline.phases) {
    if (p.type != GaitPhaseType::DoubleSupport) {
      t_single = p.t_begin;
      swing = *swingSide(p.type);
      break;
    }
  }
  ASSERT_GT(t_single, 0.0);
  c.step(standingSensors(s, t_single, swing == Side::Left ? 0.0 : 613.0, swing == Side::Left ? 613.0 : 0.0), cmd);
  EXPECT_EQ(c.phase().support, standingOn(otherSide(swing)));
  EXPECT_EQ(lib.sets[static_cast<size_t>(c.gainSet())].support, standingOn(otherSide(swing)));
  EXPECT_TRUE(c.walkingPlan()->swinging);
  EXPECT_EQ(c.walkingPlan()->swing_side, swing);
  EXPECT_TRUE(cmd.tau.allFinite());
}

// a parameter change redesigns the library and keeps the walk's phase
TEST(WalkingController, LiveTuningKeepsThePhase) {
  const engine::Scenario& s = walkInPlace();
  WalkingController c(engine::controllerContext(s), s.controller.params);
  Command cmd;
  cmd.tau.resize(s.model->nj);
  const double t_single = c.timeline().phases[2].t_begin;  // standing, initial shift, first single support
  ASSERT_EQ(c.timeline().phases[2].type == GaitPhaseType::DoubleSupport, false);
  const Side swing = *swingSide(c.timeline().phases[2].type);
  c.step(standingSensors(s, t_single, swing == Side::Left ? 0.0 : 613.0, swing == Side::Left ? 613.0 : 0.0), cmd);
  const SupportState before = c.phase().support;
  ParamValues p = s.controller.params;
  p["poses_per_contact"] = Eigen::VectorXd::Constant(1, 1.0);
  const Controller::ParamUpdate update = c.prepareParams(p);
  update(c);
  EXPECT_EQ(c.design().library->sets.size(), 3u);
  EXPECT_EQ(c.phase().support, before);
  c.step(standingSensors(s, t_single + 0.001, swing == Side::Left ? 0.0 : 613.0, swing == Side::Left ? 613.0 : 0.0),
         cmd);
  EXPECT_EQ(c.phase().support, before);
  EXPECT_EQ(c.design().library->sets[static_cast<size_t>(c.gainSet())].support, before);
  EXPECT_TRUE(cmd.tau.allFinite());
}

TEST(WalkingController, IsRegisteredWithItsParameters) {
  const ControllerType* type = findControllerType("walking_lqr");
  ASSERT_NE(type, nullptr);
  const std::vector<ParamSpec> specs = type->params();
  bool has_poses = false, has_recovery = false;
  for (const ParamSpec& spec : specs) {
    has_poses = has_poses || spec.key == "poses_per_contact";
    has_recovery = has_recovery || spec.key == "one_foot_recovery";
  }
  EXPECT_TRUE(has_poses);
  EXPECT_FALSE(has_recovery);  // the one-foot recovery's phase machine is not walking's
}

}  // namespace
}  // namespace pushsim::control
