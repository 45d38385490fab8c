// Whole walking runs through SimLoop: the walking_lqr stack (gait plan -> ZMP preview ->
// whole-body IK and feed-forward -> gain library -> foot guards) against Bullet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/runner/sim_loop.hpp"
#include "app/runner/walking_metrics.hpp"
#include "control/walking/gait_timeline.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

int signal(const control::Telemetry& telemetry, const std::string& name) {
  const auto it = std::find(telemetry.names.begin(), telemetry.names.end(), name);
  EXPECT_NE(it, telemetry.names.end()) << name;
  return static_cast<int>(it - telemetry.names.begin());
}

std::string walkInPlaceYaml(int steps, double duration, const std::string& extra = "") {
  return "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
         "\n  posture: stand_centered\n"
         "world:\n  wall:\n    position: [0.0, 0.65, 1.0]\n"
         "duration: " + std::to_string(duration) + "\n"
         "gait:\n  pattern: in_place\n  steps: " + std::to_string(steps) +
         "\n  single_support: 1.0\n  double_support: 0.1\n  start: 0.5\n"
         "controller:\n  type: walking_lqr\n" + extra;
}

struct Walk {
  bool fell = false;
  WalkingFigures figures;
  Eigen::Vector2d max_slide = Eigen::Vector2d::Zero();  // [m]
};

Walk walk(const engine::Scenario& scenario) {
  SimLoop loop(scenario);
  while (!loop.finished()) loop.tick();
  const std::optional<WalkingFigures> figures = loop.walkingFigures();
  EXPECT_TRUE(figures.has_value());
  return {loop.fall().fell, figures.value_or(WalkingFigures{}), loop.maxSoleSlide()};
}

// 16 steps at the thesis ch. 5 timing (1.0 s single, 0.1 s double support) end at 20.1 s
TEST(WalkingRun, WalksInPlaceTwentySecondsLandingEveryStepOnItsPlan) {
  TempDir dir;
  const engine::Scenario s = engine::loadScenario(dir.write("walk.yaml", walkInPlaceYaml(16, 20.5)));
  ASSERT_EQ(s.walking_plan->steps.size(), 16u);
  const Walk w = walk(s);
  const WalkingFigures& f = w.figures;
  EXPECT_FALSE(w.fell);
  EXPECT_EQ(f.steps_planned, 16);
  EXPECT_EQ(f.steps_landed, 16);
  EXPECT_EQ(f.missing_touchdowns, 0);
  EXPECT_EQ(f.unexpected_liftoffs, 0);
  // two changes per step: lift-off and touchdown
  EXPECT_EQ(f.contact_changes, 2 * 16);
  EXPECT_LT(f.max_landing_error, 0.02);
  EXPECT_LT(w.max_slide.maxCoeff(), 0.005);
  EXPECT_LT(f.max_ik_residual, 1e-6);
  EXPECT_EQ(f.feedforward_fallbacks, 0);
  // a late touchdown holds the plan back; on flat ground by a few ticks at most
  EXPECT_LT(f.max_plan_delay, 0.05);
  // the measured ZMP and CoM follow their references (docs/walking.md's table)
  EXPECT_LT(f.zmp_rmse_norm, 0.02);
  EXPECT_LT(f.com_rmse.maxCoeff(), 0.005);
  // the 5 ms direct blend: no torque jump at a contact change above the stated bound of
  // docs/walking.md
  EXPECT_LT(f.max_torque_jump_at_switch, 60.0);
  EXPECT_GT(f.max_torque_jump_elsewhere, 0.0);
}

TEST(WalkingRun, PhaseTriggeredPushStartsAtItsPhase) {
  TempDir dir;
  const std::string pushes =
      "pushes:\n  - link: chest\n    direction: [0, 1, 0]\n    profile: constant\n    force: 30\n    duration: 0.1\n"
      "    start: {phase: left_single_support, fraction: 0.4, step: 2}\n";
  const engine::Scenario s = engine::loadScenario(dir.write("walk.yaml", walkInPlaceYaml(6, 9.5, pushes)));
  ASSERT_EQ(s.pushes.size(), 1u);
  // the phase the trigger names, looked up on the timeline independently of the loader
  const control::GaitTimeline& timeline = *s.gait_timeline;
  const control::GaitPhase* phase = nullptr;
  for (const control::GaitPhase& p : timeline.phases) {
    if (p.type == control::GaitPhaseType::LeftSingleSupport && p.occurrence == 2) phase = &p;
  }
  ASSERT_NE(phase, nullptr);
  const double t_expected = phase->t_begin + 0.4 * phase->duration();
  EXPECT_NEAR(s.pushes[0].start, t_expected, 1e-12);

  SimLoop loop(s);
  const control::Telemetry& tm = loop.controller().telemetry();
  const int support = signal(tm, "support");
  double t_first_force = -1.0;
  double support_then = -1.0;
  while (!loop.finished() && t_first_force < 0.0) {
    const double t0 = loop.time();
    loop.tick();
    if (loop.record().push_force_W.norm() > 0.0) {
      t_first_force = t0;
      support_then = tm.values[support];
    }
  }
  // the push acts from the tick that contains its start
  EXPECT_LE(t_first_force, t_expected + 1e-9);
  EXPECT_GT(t_first_force, t_expected - s.world.dt - 1e-9);
  // and the robot really stands on its left foot then (SupportState::Left)
  EXPECT_EQ(support_then, 1.0);
}

}  // namespace
}  // namespace pushsim::app
