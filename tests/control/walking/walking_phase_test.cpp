#include "control/walking/walking_phase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace pushsim::control {
namespace {

constexpr double kDt = 1e-3;
constexpr double kWeight = 613.0;  // [N]

// two steps in place, left first: left swings [1, 2), right swings [2.1, 3.1)
FootstepPlan twoSteps() {
  SolePose2 start[2];
  start[0].p_W = {0.0, 0.1};
  start[1].p_W = {0.0, -0.1};
  GaitTiming timing;
  timing.t_start = 0.0;
  timing.initial_double_support = 1.0;
  timing.single_support = 1.0;
  timing.double_support = 0.1;
  return walkInPlace(start, 2, Side::Left, timing);
}

// runs the phase machine to t_end with foot forces from `forces(t, state)` (left, right), the
// soles measured where they stand or, for a swing foot, at its target plus `landing_offset`
struct PhaseRun {
  FootstepPlan plan = twoSteps();
  GaitTimeline timeline = makeGaitTimeline(plan);
  ContactEstimatorDef def = defaultContactEstimatorDef();
  WalkingPhaseState state = initialWalkingPhase(plan);
  Eigen::Vector2d landing_offset = Eigen::Vector2d::Zero();
  long tick = 0;  // the time is tick * kDt, not a running sum, so it has no drift
  std::vector<double> liftoffs, touchdowns;  // [s]

  void until(double t_end, const std::function<void(double, const WalkingPhaseState&, double f[2])>& forces) {
    for (double t = tick * kDt; t < t_end - 0.5 * kDt; t = (++tick) * kDt) {
      double f[2];
      forces(t, state, f);
      SolePose2 measured[2] = {state.stance[0], state.stance[1]};
      if (state.support != SupportState::Double) {
        const Side swing = swingFoot(state.support);
        measured[index(swing)] = plan.steps[static_cast<size_t>(state.swing_step)].target;
        measured[index(swing)].p_W += landing_offset;
      }
      const WalkingPhaseEvents ev = advanceWalkingPhase(def, plan, timeline, state, t, kDt, f, measured);
      if (ev.liftoff) liftoffs.push_back(t);
      if (ev.touchdown) touchdowns.push_back(t);
    }
  }
};

// the foot in the air carries nothing, the others share the weight; a swing foot lands at
// `touchdown_after` into its swing [s] (infinite: never)
auto groundForces(double touchdown_after) {
  return [touchdown_after](double t, const WalkingPhaseState& s, double f[2]) {
    f[0] = f[1] = 0.5 * kWeight;
    if (s.support == SupportState::Double) return;
    const int swing = index(swingFoot(s.support));
    const bool down = t - s.t_liftoff >= touchdown_after;
    f[swing] = down ? 0.3 * kWeight : 0.0;
    f[1 - swing] = down ? 0.7 * kWeight : kWeight;
  };
}

TEST(WalkingPhase, LiftsOffAtThePlannedSingleSupportAndLandsWhenTheForceSaysSo) {
  PhaseRun run;
  run.until(4.5, groundForces(1.0));
  ASSERT_EQ(run.liftoffs.size(), 2u);
  ASSERT_EQ(run.touchdowns.size(), 2u);
  EXPECT_NEAR(run.liftoffs[0], 1.0, 1e-9);
  // a touchdown is reported debounce_ticks - 1 ticks after the force crosses
  const double report = (run.def.debounce_ticks - 1) * kDt;
  EXPECT_NEAR(run.touchdowns[0], 2.0 + report, 1e-9);
  // the plan waited for it: its clock lags by the report time
  EXPECT_NEAR(run.liftoffs[1], 2.1 + report, 1e-9);
  EXPECT_EQ(run.state.steps_landed, 2);
  EXPECT_EQ(run.state.early_touchdowns, 0);
  EXPECT_EQ(run.state.late_touchdowns, 0);
  EXPECT_EQ(run.state.support, SupportState::Double);
  EXPECT_EQ(run.state.next_step, 2);
}

TEST(WalkingPhase, AnEarlyTouchdownEndsTheSwingAndKeepsThePlansClock) {
  PhaseRun run;
  run.until(2.05, groundForces(0.7));
  ASSERT_EQ(run.touchdowns.size(), 1u);
  EXPECT_NEAR(run.touchdowns[0], 1.7 + (run.def.debounce_ticks - 1) * kDt, 1e-9);
  EXPECT_EQ(run.state.early_touchdowns, 1);
  EXPECT_EQ(run.state.support, SupportState::Double);
  EXPECT_EQ(run.state.plan_delay, 0.0);
  // the next swing starts when the plan says, not earlier
  run.until(2.5, groundForces(0.7));
  ASSERT_EQ(run.liftoffs.size(), 2u);
  EXPECT_NEAR(run.liftoffs[1], 2.1, 1e-9);
}

TEST(WalkingPhase, ALateTouchdownHoldsThePlanUntilTheFootLands) {
  PhaseRun run;
  run.until(2.5, groundForces(1.2));  // 0.2 s late
  ASSERT_EQ(run.touchdowns.size(), 1u);
  const double report = (run.def.debounce_ticks - 1) * kDt;
  EXPECT_NEAR(run.touchdowns[0], 2.2 + report, 1e-9);
  EXPECT_EQ(run.state.late_touchdowns, 1);
  EXPECT_NEAR(run.state.plan_delay, 0.2 + report, 1e-9);
  // the rest of the plan is shifted by the delay
  run.until(2.5, groundForces(1.2));
  ASSERT_EQ(run.liftoffs.size(), 2u);
  EXPECT_NEAR(run.liftoffs[1], 2.1 + run.state.plan_delay, 1e-9);
}

TEST(WalkingPhase, AMissingTouchdownIsCountedOnceAndThePlanWaits) {
  PhaseRun run;
  run.until(3.0, groundForces(INFINITY));
  EXPECT_TRUE(run.touchdowns.empty());
  EXPECT_EQ(run.state.missing_touchdowns, 1);
  EXPECT_EQ(run.state.support, SupportState::Right);  // still on the right foot
  EXPECT_NEAR(run.state.plan_delay, 1.0, 1e-9);        // the clock stopped at 2.0 s
}

TEST(WalkingPhase, TheLandedSoleIsWhereItWasMeasuredAndTheErrorIsReported) {
  PhaseRun run;
  run.landing_offset = {0.01, -0.005};
  run.until(2.05, groundForces(1.0));
  ASSERT_EQ(run.state.steps_landed, 1);
  const Eigen::Vector2d target = run.plan.steps[0].target.p_W;
  EXPECT_LT((run.state.stance[0].p_W - (target + run.landing_offset)).norm(), 1e-12);
  EXPECT_NEAR(run.state.last_landing_error, run.landing_offset.norm(), 1e-12);
  EXPECT_NEAR(run.state.max_landing_error, run.landing_offset.norm(), 1e-12);
}

TEST(WalkingPhase, AStanceFootThatLosesItsLoadIsAnUnexpectedLiftoff) {
  PhaseRun run;
  run.until(0.5, [](double t, const WalkingPhaseState&, double f[2]) {
    f[0] = t > 0.3 ? 0.0 : 0.5 * kWeight;
    f[1] = kWeight - f[0];
  });
  EXPECT_EQ(run.state.unexpected_liftoffs, 1);
  EXPECT_EQ(run.state.support, SupportState::Double);  // the plan decides lift-offs
}

// thesis Table 4.1's weight shifts: the plan's single supports pass without a lift-off
TEST(WalkingPhase, APlanThatKeepsTheFeetDownNeverLiftsOff) {
  PhaseRun run;
  run.plan.lift_feet = false;
  run.until(4.0, [](double, const WalkingPhaseState&, double f[2]) { f[0] = f[1] = 0.5 * kWeight; });
  EXPECT_TRUE(run.liftoffs.empty());
  EXPECT_TRUE(run.touchdowns.empty());
  EXPECT_EQ(run.state.support, SupportState::Double);
  EXPECT_EQ(run.state.next_step, 2);  // both steps passed
  EXPECT_EQ(run.state.plan_delay, 0.0);
  EXPECT_EQ(run.state.unexpected_liftoffs, 0);
}

// the weight has left the next swing foot 50 ms before its planned lift-off (the ZMP
// reference rests on the stance sole at the end of the double support)
TEST(WalkingPhase, AFootUnloadedJustBeforeItsLiftOffIsNotAnUnexpectedLiftOff) {
  PhaseRun run;
  const auto ground = groundForces(1.0);
  run.until(4.5, [&](double t, const WalkingPhaseState& s, double f[2]) {
    ground(t, s, f);
    if (s.support == SupportState::Double && t >= 0.95 && t < 1.0) {
      f[index(Side::Left)] = 0.0;  // the left foot swings first
      f[index(Side::Right)] = kWeight;
    }
  });
  EXPECT_EQ(run.state.unexpected_liftoffs, 0);
  ASSERT_EQ(run.liftoffs.size(), 2u);
  EXPECT_NEAR(run.liftoffs[0], 1.0, 1e-9);  // the plan still lifts it at its time
  EXPECT_EQ(run.state.steps_landed, 2);
  // a stance foot that unloads is still unexpected
  PhaseRun other;
  other.until(4.5, [&](double t, const WalkingPhaseState& s, double f[2]) {
    ground(t, s, f);
    if (t >= 0.5 && t < 0.6) {
      f[index(Side::Right)] = 0.0;  // the right foot does not swing until 2.1 s
      f[index(Side::Left)] = kWeight;
    }
  });
  EXPECT_EQ(other.state.unexpected_liftoffs, 1);
  // nor does the landed foot that rests unloaded just after its touchdown (the left foot lands
  // at 2.002 s; the double support runs to 2.102 s on the plan's delayed clock)
  PhaseRun landed;
  landed.until(4.5, [&](double t, const WalkingPhaseState& s, double f[2]) {
    ground(t, s, f);
    if (s.support == SupportState::Double && t >= 2.01 && t < 2.04) {
      f[index(Side::Left)] = 10.0;
      f[index(Side::Right)] = kWeight - 10.0;
    }
  });
  EXPECT_EQ(landed.state.unexpected_liftoffs, 0);
  EXPECT_EQ(landed.state.steps_landed, 2);
}

}  // namespace
}  // namespace pushsim::control
