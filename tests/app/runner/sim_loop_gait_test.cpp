// A walk changed while it goes on, through SimLoop against Bullet: walk_in_place.yaml with its
// single support shortened mid-walk keeps walking on the new timing without falling, the
// walking controller refuses plans that contradict a step that has lifted off, a stop ends
// the walk after the started steps, and the changes replay from the saved scenario.
#include "app/runner/sim_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "app/runner/tick_log.hpp"
#include "control/walking/footstep_plan.hpp"
#include "control/walking/walking_plan_view.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "engine/scenario/scenario_writer.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

engine::Scenario walkInPlace(double duration) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/walk_in_place.yaml"));
  s.duration = duration;
  return s;
}

const control::WalkingPlanView& view(const SimLoop& loop) {
  const control::WalkingPlanView* v = loop.controller().walkingPlan();
  EXPECT_NE(v, nullptr);
  return *v;
}

void runUntil(SimLoop& loop, double t) {
  while (!loop.finished() && loop.time() < t - 1e-9) loop.tick();
}

double signal(const SimLoop& loop, const char* name) {
  const control::Telemetry& tm = loop.controller().telemetry();
  const auto it = std::find(tm.names.begin(), tm.names.end(), name);
  EXPECT_NE(it, tm.names.end()) << name;
  return tm.values[it - tm.names.begin()];
}

// runs to t, and returns the largest sideways excursion of the cart-table's ZMP (the one the
// preview's CoM plan has) from between the feet [m]: a change of the reference inside the
// preview's window makes it jump (0.75 m within 10 ms once, and the robot fell); the walk's
// own shifts keep it within the feet (0.11 m at the start, the stance soles at +-0.1 m)
double runWatchingTheCartZmp(SimLoop& loop, double t) {
  double worst = 0.0;
  while (!loop.finished() && loop.time() < t - 1e-9) {
    loop.tick();
    worst = std::max(worst, std::abs(signal(loop, "zmp_cart_y")));
  }
  return worst;
}

// every log row from now to the end, as text (for replays)
std::string logToEnd(SimLoop& loop, double t_change, const std::function<void(SimLoop&)>& change) {
  Eigen::VectorXd row(static_cast<Eigen::Index>(logColumns(loop).size()));
  std::string text;
  bool changed = false;
  while (!loop.finished()) {
    if (!changed && change && loop.time() >= t_change - 1e-9) {
      change(loop);
      changed = true;
    }
    loop.tick();
    fillLogRow(loop, row);
    for (Eigen::Index i = 0; i < row.size(); ++i) {
      engine::appendNumber(text, row[i]);
      text += ',';
    }
    text += '\n';
  }
  return text;
}

// walk_in_place: the shift from 0.5 s, step k swings over [1.5 + 1.1 k, 2.5 + 1.1 k)
TEST(SimLoopGait, ShorterSingleSupportMidWalkKeepsWalking) {
  TempDir dir;
  SimLoop loop(walkInPlace(7.0));
  ASSERT_TRUE(loop.gait().has_value());
  runUntil(loop, 2.0);  // step 0 (left) half-way through its swing
  ASSERT_EQ(view(loop).steps_started, 1);
  EXPECT_NEAR(view(loop).preview_horizon, 1.6, 1e-12);
  control::GaitDef faster = *loop.gait();
  faster.single_support = 0.7;
  faster.steps = 6;
  loop.setGait(faster);
  ASSERT_EQ(loop.scenario().events.size(), 1u);
  EXPECT_TRUE(loop.scenario().events[0].gait.has_value());
  EXPECT_EQ(loop.gait()->single_support, 0.7);
  // the swing in progress and step 1, which lifts off at 2.6 s inside the preview's 1.6 s,
  // keep their timing; the new gait starts with step 2 at 3.7 s
  const control::FootstepPlan& plan = *view(loop).plan;
  ASSERT_EQ(plan.steps.size(), 2u + 6u);
  EXPECT_EQ(plan.steps[0].single_support, 1.0);
  EXPECT_EQ(plan.steps[1].single_support, 1.0);
  EXPECT_EQ(plan.steps[2].single_support, 0.7);
  EXPECT_EQ(plan.steps[2].side, control::Side::Left);
  EXPECT_EQ(view(loop).replans, 1);
  SimLoop watched(loop.scenario());  // the same run, replayed, to watch the cart ZMP
  const std::string live_log = logToEnd(loop, 0.0, {});
  // 7 s: steps 0 and 1 land at 2.5 and 3.6 s, then one every 0.8 s: steps 2..5 by 6.8 s
  EXPECT_FALSE(loop.fall().fell) << loop.fall().reason << " at " << loop.fall().time << " s";
  EXPECT_EQ(view(loop).steps_landed, 6);
  EXPECT_EQ(signal(loop, "missing_touchdowns"), 0.0);
  EXPECT_LT(signal(loop, "max_landing_error"), 0.02);
  EXPECT_LT(signal(loop, "plan_delay"), 0.05);
  runUntil(watched, 2.0);
  EXPECT_LT(runWatchingTheCartZmp(watched, 7.0), 0.15);

  // the saved scenario carries the change as an event and replays the run exactly
  const std::filesystem::path saved = dir.path() / "session.yaml";
  engine::Scenario session = loop.scenario();
  session.duration = 7.0;
  engine::writeScenario(session, saved);
  const engine::Scenario back = engine::loadScenario(saved.string());
  ASSERT_EQ(back.events.size(), 1u);
  ASSERT_TRUE(back.events[0].gait.has_value());
  EXPECT_EQ(back.events[0].gait->single_support, 0.7);
  SimLoop replay(back);
  runUntil(replay, 2.0);
  const std::string replay_log = logToEnd(replay, 0.0, {});
  EXPECT_TRUE(replay_log == live_log) << "the replay of the gait change differs";
}

TEST(SimLoopGait, APlanThatContradictsAStartedStepIsRefused) {
  SimLoop loop(walkInPlace(3.0));
  runUntil(loop, 2.0);
  const control::WalkingPlanView& v = view(loop);
  ASSERT_EQ(v.steps_started, 1);
  const control::FootstepPlan& now = *v.plan;
  auto refused = [&](const control::FootstepPlan& p, const std::string& why) {
    try {
      loop.controller().prepareWalkingPlan(std::make_shared<const control::FootstepPlan>(p));
      ADD_FAILURE() << "accepted a plan that " << why;
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // the swinging step lands elsewhere
  control::FootstepPlan moved = now;
  moved.steps[0].target.p_W.x() += 0.05;
  EXPECT_NE(refused(moved, "moves the swinging foot's target").find("step 0 (left) has lifted off"),
            std::string::npos);
  // with the other foot
  control::FootstepPlan other = now;
  other.steps[0].side = control::Side::Right;
  EXPECT_NE(refused(other, "swings the other foot").find("the right foot instead"), std::string::npos);
  // on another timing: the swing would have begun elsewhere
  control::FootstepPlan late = now;
  late.initial_double_support += 0.3;
  EXPECT_NE(refused(late, "moves the swing in time").find("the walk is in right_single_support of step 0"),
            std::string::npos);
  // fewer steps than have lifted off
  control::FootstepPlan none = now;
  none.steps.clear();
  none.t_start = 0.0;
  EXPECT_FALSE(refused(none, "drops the swinging step").empty());
  EXPECT_THROW(loop.controller().prepareWalkingPlan(nullptr), std::invalid_argument);
  // later steps may change: accepted (and not applied)
  control::FootstepPlan later = now;
  later.steps[3].single_support = 0.6;
  EXPECT_NO_THROW(loop.controller().prepareWalkingPlan(std::make_shared<const control::FootstepPlan>(later)));
  // nothing changed
  EXPECT_EQ(view(loop).plan.get(), &now);
  EXPECT_EQ(view(loop).replans, 0);
  EXPECT_TRUE(loop.scenario().events.empty());
}

TEST(SimLoopGait, StopEndsTheWalkAndStartWalksAgain) {
  SimLoop loop(walkInPlace(10.5));
  runUntil(loop, 2.0);
  loop.stopWalking();
  // step 1 lifts off inside the preview's window (2.6 s) and stays, then the closing step:
  // in place, the left foot where it stands, landing at 4.7 s; the recentring ends at 5.8 s
  ASSERT_EQ(view(loop).plan->steps.size(), 3u);
  EXPECT_EQ(view(loop).plan->steps[2].side, control::Side::Left);
  EXPECT_LT(runWatchingTheCartZmp(loop, 6.0), 0.15);
  EXPECT_FALSE(loop.fall().fell) << loop.fall().reason;
  EXPECT_FALSE(view(loop).walking);
  EXPECT_EQ(view(loop).steps_landed, 3);
  EXPECT_THROW(loop.stopWalking(), std::invalid_argument);  // nothing to stop
  // standing: a new walk from where the feet are, its shift beginning 1 s later
  control::GaitDef two = *loop.gait();
  two.steps = 2;
  loop.setGait(two);
  EXPECT_EQ(view(loop).plan->steps.size(), 2u);
  EXPECT_NEAR(view(loop).plan->t_start, 7.0 - view(loop).plan_delay, 1e-9);
  EXPECT_LT(runWatchingTheCartZmp(loop, 10.5), 0.15);
  EXPECT_FALSE(loop.fall().fell) << loop.fall().reason;
  EXPECT_EQ(view(loop).steps_landed, 5);  // steps 0 and 1 of the new walk by 10.1 s
  ASSERT_EQ(loop.scenario().events.size(), 2u);
  EXPECT_TRUE(loop.scenario().events[0].stop_walking);
  EXPECT_TRUE(loop.scenario().events[1].gait.has_value());
}

// too close to the end of a walk, a new gait would change the reference right ahead: the
// preview's answer would throw the CoM off (at 12.0 s it moved the cart ZMP 1.1 m and the
// robot fell), so the controller refuses; once the robot stands a new walk starts
TEST(SimLoopGait, ChangesTooLateForThePreviewAreRefused) {
  SimLoop loop(walkInPlace(14.0));
  runUntil(loop, 12.0);  // the last step (9) swings until 12.4 s; the recentring 12.5..13.5 s
  control::GaitDef more = *loop.gait();
  more.steps = 2;
  more.single_support = 0.8;
  try {
    loop.setGait(more);
    ADD_FAILURE() << "accepted a change 0.5 s ahead";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the CoM planned on the old one would move its ZMP by"), std::string::npos) << what;
    // the last step's double support (12.4 s on the plan's clock) would shift to a next step
    EXPECT_NE(what.find("from 12.4"), std::string::npos) << what;
  }
  EXPECT_TRUE(loop.scenario().events.empty());
  EXPECT_EQ(view(loop).replans, 0);
  runUntil(loop, 12.7);  // recentring: a new walk would send the reference back at once
  EXPECT_FALSE(view(loop).walking);
  EXPECT_THROW(loop.setGait(more), std::invalid_argument);
  runUntil(loop, 13.6);  // standing
  loop.setGait(more);
  EXPECT_EQ(view(loop).replans, 1);
  EXPECT_LT(runWatchingTheCartZmp(loop, 14.0), 0.15);
  EXPECT_FALSE(loop.fall().fell) << loop.fall().reason;
}

TEST(SimLoopGait, BadGaitsAreRefusedAndChangeNothing) {
  SimLoop walk(walkInPlace(2.0));
  runUntil(walk, 1.0);
  control::GaitDef far = *walk.gait();
  far.pattern = control::GaitPattern::Forward;
  far.step_length = 0.6;  // beyond reach.forward 0.35 m
  try {
    walk.setGait(far);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ahead"), std::string::npos) << e.what();
  }
  control::GaitDef odd = *walk.gait();
  odd.pattern = control::GaitPattern::TurnLeft;
  odd.steps = 3;
  EXPECT_THROW(walk.setGait(odd), std::invalid_argument);
  EXPECT_TRUE(walk.scenario().events.empty());
  EXPECT_EQ(view(walk).replans, 0);
  EXPECT_EQ(walk.gait()->pattern, control::GaitPattern::InPlace);

  // a controller that does not walk
  engine::Scenario stand = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  SimLoop loop(stand);
  try {
    loop.setGait(control::defaultGaitDef());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "the controller 'pd_posture' does not walk");
  }
  EXPECT_THROW(loop.stopWalking(), std::invalid_argument);
  EXPECT_THROW(loop.controller().prepareWalkingPlan(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::app
