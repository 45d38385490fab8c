// Full simulations (Bullet, SimLoop) of the thesis' Fig. 3.4 experiment: a 150 N, 0.1 s torso
// push (15 N s) from behind and the same push from the front are both recovered by
// LQR-momentum in double support, standing in `stand_centered` (CoM over the centre of the
// support polygon: see scenarios/lqr_push_double_support.yaml). PD-diag, the diagonal of the
// same gains, does not recover from the 15 N s push.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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
// recover from the 15 N s push from behind (it falls, or its CoM does not come back): maxpush
// gives it 13.0 N s from either side in this posture, against 21.7 / 20.7 for the LQR
// (docs/lqr.md)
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


// a shipped scenario's text with the asset paths made absolute, so that a variant of it can be
// written elsewhere
std::string shippedText(const std::string& name) {
  std::string text = pushsim::testing::readFile(pushsim::testing::sourcePath("scenarios/" + name));
  const std::string rel = "../assets";
  const std::string abs = pushsim::testing::sourcePath("assets");
  for (std::size_t at = text.find(rel); at != std::string::npos; at = text.find(rel, at + abs.size())) {
    text.replace(at, rel.size(), abs);
  }
  return text;
}

// PD-diag stands, in double support and on either foot, for 20 s: with the gravity
// compensation of the measured state (pd_diag_controller.hpp) instead of the LQR's constant
// tau0. Before, it fell after 5.1 s standing (the pelvis pitching forward on the hips), and
// after 3.97 / 3.75 s on the left / right foot. Bound: the CoM within 2 mm of its start
// (measured 0.15 mm in double support, 0.37 / 0.56 mm on the left / right foot); the walking
// controller blends through this PD on every contact change (thesis sec. 4.4).
TEST(LqrPushRecovery, PdDiagStandsTwentySecondsInDoubleSupportAndOnEitherFoot) {
  for (const char* posture : {"stand", "one_foot_left", "one_foot_right"}) {
    engine::Scenario s = engine::loadScenario(pushsim::testing::sourcePath(
        std::string(posture) == "stand" ? "scenarios/lqr_stand.yaml" : "scenarios/single_support_push.yaml"));
    if (std::string(posture) == "one_foot_right") {
      pushsim::testing::TempDir dir;
      std::string text = shippedText("single_support_push.yaml");
      text.replace(text.find("posture: one_foot_left"), 22, "posture: one_foot_right");
      s = engine::loadScenario(dir.write("right.yaml", text));
    }
    ASSERT_EQ(s.posture_name, posture);
    s.controller.type = "pd_diag";  // the parameters of lqr_momentum
    s.pushes.clear();
    s.duration = 20.0;
    SimLoop loop(s);
    const RunResult r = runHeadless(loop, RunOptions{});
    EXPECT_EQ(r.status, RunStatus::Completed) << posture;
    EXPECT_FALSE(r.fell) << posture << ": " << loop.fall().reason;
    EXPECT_LT(loop.maxComDeviation(), 0.002) << posture;
  }
}

// ... and it recovers some pushes, fewer than the LQR: 10 N s from behind and then from the
// front in `stand_centered` (its maxpush limit there is 13.0 N s both ways, the LQR's 21.7 /
// 20.7), and 5 N s sideways on one foot (scenarios/single_support_push.yaml; limits 5.8 / 5.9
// N s against the LQR's 9.75 / 10.4)
TEST(LqrPushRecovery, PdDiagRecoversSmallerPushes) {
  engine::Scenario s =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_double_support.yaml"));
  s.controller.type = "pd_diag";
  ASSERT_EQ(s.pushes.size(), 2u);
  for (engine::PushDef& push : s.pushes) push.force = 100.0;  // 10 N s
  expectRecoversFrontAndBack(s, 10.0);

  engine::Scenario one = engine::loadScenario(pushsim::testing::sourcePath("scenarios/single_support_push.yaml"));
  one.controller.type = "pd_diag";
  SimLoop loop(one);
  const RunResult r = runHeadless(loop, RunOptions{});
  EXPECT_FALSE(r.fell) << loop.fall().reason;
  EXPECT_NEAR(std::abs(loop.pushImpulses()[0].y()), 5.0, 1e-9);
  EXPECT_LT(r.final_com_deviation, 0.02);
}

// Tick-to-tick variation of the measured ZMP and the foot forces after the far foot of a
// one-foot recovery is put back (scenarios/lqr_push_sideways.yaml), from 0.15 s after the
// touchdown (the foot has flattened: its landing impacts are over by then) through the
// recentring and the double support after it, until the next push or the end. Standing before
// the push they change by 1e-8 m and 4e-5 N per tick. Here the weight shifts from one foot to
// both over recenter_time (1 s): measured at most 0.83 mm and 1.5 N per tick, median 0.012 mm
// and 0.02 N (with pushes of 23-28 N s instead of 26: at most 2.0 mm and 3.7 N). Bounds: 3 mm
// and 6 N per tick, median 0.1 mm and 0.5 N, ten times below the chatter. Before the fix the feet
// chattered there: the ZMP and the forces alternated tick to tick by a median 2.1-2.7 cm and
// 55 N, because Bullet's friction anchors of the re-landed foot held internal forces and one
// corner sat on the friction cone (engine/world/physics_world.cpp, docs/lqr.md). Whether
// Bullet's own per-point anchors (rigid_friction_anchors off) chatter is decided by rounding:
// they did at 26 N s and at none of 23-28 N s once the push's tick boundaries moved by an ulp,
// so the test runs several impulses with the fix on rather than requiring the chatter back.
struct TickJumps {
  std::vector<double> zmp, force;  // |d zmp_y| [m], max(|d f_left|, |d f_right|) [N] per tick
};

TickJumps jumpsAfterTouchdowns(const engine::Scenario& s) {
  TickJumps j;
  SimLoop loop(s);
  control::SupportPhase previous = control::SupportPhase::Double;
  double touchdown = -1.0, last_zmp = 0.0, last_left = 0.0, last_right = 0.0;
  bool have_last = false;
  RunOptions options;
  options.on_tick = [&](const SimLoop& l) {
    const auto& lqr = static_cast<const control::LqrController&>(l.controller());
    const control::SupportPhase phase = lqr.supportState().phase;
    if (previous == control::SupportPhase::Lowering && phase == control::SupportPhase::Recentering) {
      touchdown = l.time();
    }
    previous = phase;
    const engine::ContactReport& c = l.world().contacts();
    const double t = l.time();
    bool before_next_push = true;
    for (const engine::PushDef& p : s.pushes) {
      if (p.start > touchdown && t >= p.start) before_next_push = false;
    }
    const bool in_window = touchdown >= 0.0 && t >= touchdown + 0.15 && before_next_push;
    if (in_window && have_last) {
      j.zmp.push_back(std::abs(c.zmp_W.y() - last_zmp));
      j.force.push_back(std::max(std::abs(c.left_foot.normal_force - last_left),
                                 std::abs(c.right_foot.normal_force - last_right)));
    }
    have_last = in_window;
    last_zmp = c.zmp_W.y();
    last_left = c.left_foot.normal_force;
    last_right = c.right_foot.normal_force;
  };
  const RunResult r = runHeadless(loop, options);
  EXPECT_FALSE(r.fell) << loop.fall().reason;
  return j;
}

double median(std::vector<double> x) {
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2), x.end());
  return x[x.size() / 2];
}

TEST(LqrPushRecovery, FeetDoNotChatterAfterTheFarFootIsPutBack) {
  const engine::Scenario shipped =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_push_sideways.yaml"));
  ASSERT_TRUE(shipped.world.rigid_friction_anchors);
  for (const double force : {230.0, 260.0, 280.0}) {  // [N] for 0.1 s; the shipped one is 260
    SCOPED_TRACE(force);
    engine::Scenario s = shipped;
    for (engine::PushDef& p : s.pushes) p.force = force;
    const TickJumps j = jumpsAfterTouchdowns(s);
    // two touchdowns, each followed by 2.0-2.7 s of recentring and double support
    ASSERT_GT(j.zmp.size(), 3500u);
    EXPECT_LT(*std::max_element(j.zmp.begin(), j.zmp.end()), 0.003);
    EXPECT_LT(*std::max_element(j.force.begin(), j.force.end()), 6.0);
    EXPECT_LT(median(j.zmp), 1e-4);
    EXPECT_LT(median(j.force), 0.5);
  }
}

}  // namespace
}  // namespace pushsim::app
