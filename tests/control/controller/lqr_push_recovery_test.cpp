// Full simulations (Bullet, SimLoop) of the thesis' Fig. 3.4 experiment: a 150 N, 0.1 s torso
// push (15 N s) from behind and the same push from the front are both recovered by
// LQR-momentum in double support, standing in `stand_centered` (CoM over the centre of the
// support polygon: see scenarios/lqr_push_double_support.yaml). PD-diag, the diagonal of the
// same gains, does not recover from the 15 N s push.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/runner/headless_run.hpp"
#include "control/controller/lqr_controller.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

TEST(LqrPushRecovery, LqrMomentumRecoversTorsoPushesFromBehindAndFront) {
  const engine::Scenario s =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_double_support.yaml"));
  ASSERT_EQ(s.controller.type, "lqr_momentum");
  ASSERT_EQ(s.posture_name, "stand_centered");
  ASSERT_EQ(s.pushes.size(), 2u);
  SimLoop loop(s);
  double max_dev_after_first = 0.0;
  RunOptions options;
  options.on_tick = [&](const SimLoop& l) {
    if (l.time() < s.pushes[1].start) max_dev_after_first = l.maxComDeviation();
  };
  const RunResult r = runHeadless(loop, options);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_FALSE(r.fell) << loop.fall().reason;
  EXPECT_NEAR(loop.pushImpulses()[0].x(), 15.0, 1e-9);
  EXPECT_NEAR(loop.pushImpulses()[1].x(), -15.0, 1e-9);
  // a real disturbance, and a recovery: the CoM is back within 2 cm 3 s after the last push
  EXPECT_GT(max_dev_after_first, 0.01);
  EXPECT_LT(r.final_com_deviation, 0.02);
  EXPECT_LT(loop.maxSoleSlide().maxCoeff(), 0.01);
}

// sideways the push unloads the far foot; with the contact wrench guard (the default) the
// welded-foot gains no longer pull it up, and 15 N s from either side (150 N for 0.1 s; the
// thesis' robot took 8.1-8.6 N s lateral) is recovered. Without the guard the robot fell from
// 10 N s on (docs/lqr.md).
TEST(LqrPushRecovery, LqrMomentumRecoversSidewaysPushesWithTheContactWrenchGuard) {
  for (const double side : {1.0, -1.0}) {
    engine::Scenario s =
        engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_double_support.yaml"));
    ASSERT_GE(s.controller.params.at("cop_guard")[0], 0.5);
    s.pushes.resize(1);
    s.pushes[0].direction_W = Eigen::Vector3d(0.0, side, 0.0);
    s.pushes[0].force = 150.0;
    s.duration = s.pushes[0].start + s.pushes[0].duration + 3.0;
    SimLoop loop(s);
    const RunResult r = runHeadless(loop, RunOptions{});
    EXPECT_FALSE(r.fell) << "side " << side << ": " << loop.fall().reason;
    EXPECT_NEAR(loop.pushImpulses()[0].y(), 15.0 * side, 1e-9);
    EXPECT_LT(r.final_com_deviation, 0.02) << "side " << side;
  }
}

// scenarios/lqr_push_sideways.yaml: 26 N s from the right, then from the left (260 N for
// 0.1 s), past what both feet hold (22-23 N s, docs/lqr.md). With one-foot recovery the robot
// lifts the far foot, catches each push on the other, puts the foot down and shifts back;
// without it the first push is already not recovered
TEST(LqrPushRecovery, OneFootRecoveryCatchesSidewaysPushesBothFeetCannot) {
  engine::Scenario s =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_sideways.yaml"));
  ASSERT_GE(s.controller.params.at("one_foot_recovery")[0], 0.5);
  ASSERT_EQ(s.pushes.size(), 2u);
  ASSERT_GT(s.pushes[0].direction_W.y(), 0.0);
  std::vector<control::Stance> stances;  // every one-foot phase's stance foot, in order
  Eigen::Vector2d max_lift = Eigen::Vector2d::Zero();  // of the left and right soles [m]
  bool back_in_double_support = false;
  {
    SimLoop loop(s);
    control::SupportPhase previous = control::SupportPhase::Double;
    RunOptions options;
    options.on_tick = [&](const SimLoop& l) {
      const auto& lqr = static_cast<const control::LqrController&>(l.controller());
      const control::SupportSwitchState& st = lqr.supportState();
      if (st.phase == control::SupportPhase::OneFoot && previous != control::SupportPhase::OneFoot) {
        stances.push_back(st.stance);
      }
      previous = st.phase;
      if (!stances.empty() && st.phase == control::SupportPhase::Double) back_in_double_support = true;
      max_lift = max_lift.cwiseMax(Eigen::Vector2d(l.record().p_WLeftSole.z(), l.record().p_WRightSole.z()));
    };
    const RunResult r = runHeadless(loop, options);
    EXPECT_FALSE(r.fell) << loop.fall().reason;
    EXPECT_NEAR(loop.pushImpulses()[0].y(), 26.0, 1e-9);
    EXPECT_NEAR(loop.pushImpulses()[1].y(), -26.0, 1e-9);
    EXPECT_LT(r.final_com_deviation, 0.02);
    EXPECT_TRUE(back_in_double_support);
    // pushed to the left it stands on the left foot, then on the right
    EXPECT_EQ(stances, (std::vector<control::Stance>{control::Stance::Left, control::Stance::Right}));
    EXPECT_GT(max_lift.minCoeff(), 0.01);
    // each foot lands within 2 cm of where it was lifted (measured 1.0 cm: it swings out in
    // the air to catch the push and comes back short of its place)
    EXPECT_LT(loop.maxSoleSlide().maxCoeff(), 0.02);
  }
  s.controller.params.at("one_foot_recovery")[0] = 0.0;
  s.pushes.resize(1);
  s.duration = s.pushes[0].start + s.pushes[0].duration + 3.0;
  SimLoop loop(s);
  const RunResult r = runHeadless(loop, RunOptions{});
  EXPECT_TRUE(r.fell || r.final_com_deviation > 0.02);
}

// runs a shipped scenario with a push from behind and one from the front, both of
// `impulse` [N s], and expects both to be recovered
void expectRecoversFrontAndBack(const engine::Scenario& s, double impulse) {
  SimLoop loop(s);
  const RunResult r = runHeadless(loop, RunOptions{});
  EXPECT_FALSE(r.fell) << loop.fall().reason;
  EXPECT_NEAR(loop.pushImpulses()[0].x(), impulse, 1e-9);
  EXPECT_NEAR(loop.pushImpulses()[1].x(), -impulse, 1e-9);
  EXPECT_LT(r.final_com_deviation, 0.02);
}

// through the robot's joint sensing (noise, finite differences, 25 Hz filters) with the
// R_acc the sampled check accepts, 6 N s from behind and then from the front are recovered
TEST(LqrPushRecovery, RecoversThroughTheRobotsJointSensing) {
  const engine::Scenario s =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_robot_sensing.yaml"));
  ASSERT_GT(s.actuation.joint_sensing.cutoff, 0.0);
  ASSERT_TRUE(s.actuation.joint_sensing.filter_velocity);
  expectRecoversFrontAndBack(s, 6.0);
}

// the same through the eq. 2.2 torque loop as well (the robot's whole actuation chain): 10 N s
// from behind and then from the front are recovered. Before each joint's plant was sized to
// its actuator the wrists chattered in this loop and the robot fell within 5 s standing.
TEST(LqrPushRecovery, RecoversThroughTheTorqueLoopAndTheJointSensing) {
  const engine::Scenario s = engine::loadScenario(
      pushsim::testing::sourcePath("scenarios/lqr_push_robot_actuation.yaml"));
  ASSERT_EQ(s.actuation.torque_loop.source, control::TorqueSource::Hydraulic);
  ASSERT_EQ(s.actuation.torque_loop.inner_rate, 5000.0);
  ASSERT_TRUE(s.actuation.joint_sensing.filter_velocity);
  expectRecoversFrontAndBack(s, 10.0);
}

// the thesis' baseline: the independent-joint PD with the diagonal of the same gains does not
// recover from the 15 N s push from behind (it falls, or its CoM does not come back). With our
// default costs it does not even hold the standing posture still (docs/lqr.md), so this
// checks the comparison, not a margin.
TEST(LqrPushRecovery, PdDiagDoesNotRecoverTheSamePush) {
  engine::Scenario s =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_double_support.yaml"));
  s.controller.type = "pd_diag";  // its parameters are those of lqr_momentum
  s.pushes.resize(1);
  s.duration = s.pushes[0].start + s.pushes[0].duration + 3.0;
  s.fall.continue_after = 0.0;
  SimLoop loop(s);
  const RunResult r = runHeadless(loop, RunOptions{});
  EXPECT_NEAR(loop.pushImpulses()[0].x(), 15.0, 1e-9);
  EXPECT_TRUE(r.fell || r.final_com_deviation > 0.02)
      << "final CoM deviation " << r.final_com_deviation;
}

}  // namespace
}  // namespace pushsim::app
