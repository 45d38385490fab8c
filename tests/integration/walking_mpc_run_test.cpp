// Walking with the footstep MPC (planner mpc) and the whole-body ID-QP (stabilizer id_qp)
// against Bullet: every step lands, the planned steps keep their reach and the wall clearance
// all the way, and a push that the walk on fixed footsteps cannot take is recovered by moving
// the steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "app/runner/headless_run.hpp"
#include "app/runner/sim_loop.hpp"
#include "app/runner/walking_metrics.hpp"
#include "control/controller/walking_controller.hpp"
#include "control/model/kinematics.hpp"
#include "control/walking/footstep_checks.hpp"
#include "engine/scenario/scenario_error.hpp"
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

// walking in place beside the wall (its face at y = 0.6 m), the thesis ch. 5 timing
std::string walkYaml(int steps, double duration, const std::string& planner, const std::string& pushes = "") {
  return "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
         "\n  posture: stand_centered\n"
         "world:\n  wall:\n    position: [0.0, 0.65, 1.0]\n"
         "duration: " + std::to_string(duration) + "\n"
         "gait:\n  pattern: in_place\n  steps: " + std::to_string(steps) +
         "\n  single_support: 1.0\n  double_support: 0.1\n  start: 0.5\n" + pushes +
         "controller:\n  type: walking_lqr\n  planner: " + planner + "\n  stabilizer: id_qp\n";
}

struct MpcWalk {
  bool fell = false;
  WalkingFigures figures;
  control::FootstepPlan nominal, live;
  double min_wall_distance = 1e9;  // of every step the MPC planned, over the run [m]
};

MpcWalk run(const engine::Scenario& s) {
  SimLoop loop(s);
  const control::Telemetry& tm = loop.controller().telemetry();
  const bool mpc = std::find(tm.names.begin(), tm.names.end(), "mpc_step_x") != tm.names.end();
  const int sx = mpc ? signal(tm, "mpc_step_x") : -1, sy = mpc ? signal(tm, "mpc_step_y") : -1;
  const control::WallLine wall{{0.0, 0.6}, {0.0, -1.0}};
  MpcWalk w;
  while (!loop.finished()) {
    loop.tick();
    if (mpc && std::isfinite(tm.values[sx])) {
      w.min_wall_distance = std::min(w.min_wall_distance, control::wallDistance(wall, {tm.values[sx], tm.values[sy]}));
    }
  }
  w.fell = loop.fall().fell;
  w.figures = loop.walkingFigures().value_or(WalkingFigures{});
  const auto* c = dynamic_cast<const control::WalkingController*>(&loop.controller());
  EXPECT_NE(c, nullptr);
  if (c != nullptr) {
    w.nominal = c->plan();
    w.live = c->livePlan();
  }
  return w;
}

TEST(WalkingMpcRun, WalksInPlaceLandingEveryStepInsideItsReach) {
  TempDir dir;
  const engine::Scenario s = engine::loadScenario(dir.write("walk.yaml", walkYaml(6, 9.5, "mpc")));
  const MpcWalk w = run(s);
  const WalkingFigures& f = w.figures;
  EXPECT_FALSE(w.fell);
  EXPECT_EQ(f.steps_planned, 6);
  EXPECT_EQ(f.steps_landed, 6);
  EXPECT_EQ(f.missing_touchdowns, 0);
  EXPECT_EQ(f.unexpected_liftoffs, 0);
  ASSERT_TRUE(f.mpc);
  EXPECT_EQ(f.mpc_failures, 0);
  EXPECT_EQ(f.recovery_walks, 0);
  // undisturbed the steps are feasible: the slack is the penalty's rounding, not a shortfall
  EXPECT_LT(f.max_mpc_slack, 1e-3);
  ASSERT_TRUE(f.id_qp);
  EXPECT_EQ(f.idqp_fallbacks, 0);
  EXPECT_LT(f.zmp_rmse_norm, 0.02);
  EXPECT_LT(f.max_landing_error, 0.02);
  // what the MPC planned kept the wall clearance, and the walk it left keeps every reach
  EXPECT_GE(w.min_wall_distance, s.gait->wall_clearance - 1e-9);
  control::FootstepCheckDef check;
  check.wall_clearance = s.gait->wall_clearance;
  check.reach = s.gait->reach;
  EXPECT_TRUE(control::checkFootstepPlan(w.live, check, control::WallLine{{0.0, 0.6}, {0.0, -1.0}}).empty());
  // undisturbed in place, it steps where the plan said, within a centimetre
  for (size_t k = 0; k < w.live.steps.size(); ++k) {
    EXPECT_LT((w.live.steps[k].target.p_W - w.nominal.steps[k].target.p_W).norm(), 0.01) << k;
  }
}

// pushed backward 28 N s in the third left single support (the experiment of thesis Fig. 5.6,
// docs/mpc.md): on its fixed footsteps the walk falls, with the MPC it steps back and goes on
std::string backwardPush(double impulse) {
  return "pushes:\n  - link: chest\n    point: [0.0, 0.0, 0.2]\n    direction: [-1.0, 0.0, 0.0]\n"
         "    start: {phase: left_single_support, fraction: 0.4, step: 3}\n    profile: constant\n"
         "    force: " + std::to_string(impulse / 0.1) + "\n    duration: 0.1\n";
}

TEST(WalkingMpcRun, APushTheFixedFootstepsCannotTakeIsRecoveredByMovingTheSteps) {
  TempDir dir;
  const MpcWalk fixed = run(engine::loadScenario(dir.write("preview.yaml", walkYaml(8, 12.0, "preview", backwardPush(28.0)))));
  EXPECT_TRUE(fixed.fell || fixed.figures.steps_landed < fixed.figures.steps_planned);
  const MpcWalk moved = run(engine::loadScenario(dir.write("mpc.yaml", walkYaml(8, 12.0, "mpc", backwardPush(28.0)))));
  EXPECT_FALSE(moved.fell);
  EXPECT_EQ(moved.figures.steps_landed, moved.figures.steps_planned);
  // it stepped back: some step landed more than 2 cm behind its place in the plan
  double back = 0.0;
  for (size_t k = 0; k < moved.live.steps.size(); ++k) {
    back = std::max(back, moved.nominal.steps[k].target.p_W.x() - moved.live.steps[k].target.p_W.x());
  }
  EXPECT_GT(back, 0.02);
  // and never broke its reach
  control::FootstepCheckDef check;
  EXPECT_TRUE(control::checkFootstepPlan(moved.live, check, control::WallLine{{0.0, 0.6}, {0.0, -1.0}}).empty());
}

// standing, a 15 N s chest push forward: with rigidly held soles (idqp_stance_damping 0) the
// feet rock onto their toes, the QP keeps asking them to stay flat and the robot falls; the
// default damping brakes the rocking sole and the ID-QP holds the push (docs/id_qp.md)
TEST(WalkingMpcRun, TheStanceDampingHoldsAStandingPushTheRigidContactFallsFrom) {
  TempDir dir;
  const auto standing = [&](const std::string& name, const std::string& extra) {
    return engine::loadScenario(dir.write(
        name, "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                  "\n  posture: stand_centered\nworld:\n  wall: {enabled: false}\nduration: 4.0\n"
                  "pushes:\n  - link: chest\n    point: [0.0, 0.0, 0.2]\n    direction: [1.0, 0.0, 0.0]\n"
                  "    start: 1.0\n    profile: constant\n    force: 150\n    duration: 0.1\n"
                  "controller:\n  type: walking_lqr\n  planner: mpc\n  stabilizer: id_qp\n" + extra));
  };
  const MpcWalk rigid = run(standing("rigid.yaml", "  idqp_stance_damping: 0\n"));
  EXPECT_TRUE(rigid.fell);
  SimLoop loop(standing("damped.yaml", ""));
  const RunResult r = runHeadless(loop, RunOptions{});
  EXPECT_FALSE(r.fell);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_LT(r.final_com_deviation, 0.02);
}

// the ID-QP's joint stops (idqp_limit_braking, docs/id_qp.md): standing, 22 N s on the chest
// forward. Without them the arms swing into their stops, the right wrist 0.059 rad past one (a
// soft stop hit at speed); with the bounds every joint stays within 0.02 rad of its stops
// (0.012 measured), the bounds hold at some ticks, no tick has to drop them, and it stands
TEST(WalkingMpcRun, TheJointStopBoundsKeepTheArmsOffTheirStops) {
  TempDir dir;
  const auto overshoot = [&](const std::string& name, const std::string& extra, double* active, double* relaxed) {
    engine::Scenario s = engine::loadScenario(dir.write(
        name, "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                  "\n  posture: stand_centered\nworld:\n  wall: {enabled: false}\nduration: 3.0\n"
                  "pushes:\n  - link: chest\n    point: [0.0, 0.0, 0.2]\n    direction: [1.0, 0.0, 0.0]\n"
                  "    start: 1.0\n    profile: constant\n    force: 220\n    duration: 0.1\n"
                  "controller:\n  type: walking_lqr\n  planner: mpc\n  stabilizer: id_qp\n" + extra));
    s.output.log = false;
    SimLoop loop(s);
    const control::Model& m = loop.model();
    const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
    const control::Telemetry& tm = loop.controller().telemetry();
    const int limits = signal(tm, "idqp_limits_active"), relaxations = signal(tm, "idqp_limits_relaxed");
    double worst = 0.0;
    while (!loop.finished()) {
      loop.tick();
      const Eigen::VectorXd& q = loop.record().q;
      for (int j = 0; j < m.nj; ++j) {
        const double qj = q[m.bodies[static_cast<std::size_t>(j + 1)].idx_q];
        worst = std::max({worst, qj - hi[j], lo[j] - qj});
      }
      *active = std::max(*active, tm.values[limits]);
      *relaxed = tm.values[relaxations];
    }
    EXPECT_FALSE(loop.fall().fell) << name;
    return worst;
  };
  double active = 0.0, relaxed = 0.0;
  const double free = overshoot("free.yaml", "", &active, &relaxed);
  EXPECT_EQ(active, 0.0);
  EXPECT_GT(free, 0.04);
  const double bounded = overshoot("bounded.yaml", "  idqp_limit_braking: 20\n", &active, &relaxed);
  EXPECT_LT(bounded, 0.02);
  EXPECT_GE(active, 1.0);
  EXPECT_EQ(relaxed, 0.0);
}

// thesis Alg. 1: walking beside the wall, a 28 N s push towards it makes the MPC ask for slack,
// and the hand on the wall's side goes to a point it reaches (the contact selection's, among
// those it reaches as soon as the nearest) and touches the wall there
TEST(WalkingMpcRun, APushTowardsTheWallSendsTheHandToAReachablePoint) {
  TempDir dir;
  const std::string push =
      "pushes:\n  - link: chest\n    point: [0.0, 0.0, 0.2]\n    direction: [0.0, 1.0, 0.0]\n"
      "    start: {phase: left_single_support, fraction: 0.4, step: 3}\n    profile: constant\n"
      "    force: 280\n    duration: 0.1\n";
  std::string yaml = walkYaml(8, 9.5, "mpc", push) + "  hand_contact: on\n";
  yaml.replace(yaml.find("world:\n"), 7,
               "world:\n  contact_points:\n    grid: {along: [-0.4, 0.4, 5], height: [0.7, 1.3, 4], friction: 0.8}\n");
  engine::Scenario s = engine::loadScenario(dir.write("hand.yaml", yaml));
  s.output.log = false;  // the controller's hand turns the reach check on by itself
  SimLoop loop(s);
  const control::Telemetry& tm = loop.controller().telemetry();
  const int phase = signal(tm, "hand_phase"), contact = signal(tm, "hand_contact"), force = signal(tm, "hand_force"),
            slack = signal(tm, "hand_slack"), force_ref = signal(tm, "hand_force_ref");
  double slack_at_reach = -1.0, max_force = 0.0, force_ref_outside_contact = 0.0;
  int chosen = -1;
  bool reachable_when_chosen = false, touched = false;
  while (!loop.finished()) {
    const double before = tm.values[phase];
    loop.tick();
    if (before == 0.0 && tm.values[phase] == 1.0) {
      slack_at_reach = tm.values[slack];
      chosen = static_cast<int>(tm.values[contact]);
      const ContactReachState* reach = loop.contactReach();
      reachable_when_chosen = reach != nullptr && reach->arm[static_cast<size_t>(chosen)] == ReachingArm::Left;
    }
    touched |= tm.values[phase] == 2.0;
    max_force = std::max(max_force, tm.values[force]);
    // the hand asks the wall for a force in contact only: none before, none after the release
    if (tm.values[phase] != 2.0) force_ref_outside_contact = std::max(force_ref_outside_contact, tm.values[force_ref]);
  }
  EXPECT_EQ(force_ref_outside_contact, 0.0);
  EXPECT_GT(slack_at_reach, 0.005);
  ASSERT_GE(chosen, 0);
  EXPECT_TRUE(reachable_when_chosen);
  EXPECT_TRUE(touched);
  EXPECT_GE(max_force, 5.0);
  // summary.json's account of it: the reach, and the contact at the chosen point with its force
  const std::optional<WalkingFigures> w = loop.walkingFigures();
  ASSERT_TRUE(w.has_value());
  ASSERT_TRUE(w->hand);
  EXPECT_GE(w->hand_reaches, 1);
  ASSERT_GE(w->hand_contacts_made, 1);
  ASSERT_EQ(static_cast<int>(w->hand_contacts.size()), w->hand_contacts_made);
  EXPECT_EQ(w->hand_contacts[0].point, chosen);
  EXPECT_GE(w->hand_contacts[0].peak_force, 5.0);
  if (w->hand_contacts[0].end >= 0.0) {
    EXPECT_GT(w->hand_contacts[0].end, w->hand_contacts[0].start);
  }
}

// thesis Fig. 5.6's 0-step case (scenarios/wall_recovery_0step.yaml): with the wall 0.6 m away
// no step can go towards it, and 15 N s towards it is a fall (the forearm hits the wall) without
// the hand; with it the palm goes to a point on the wall's face, the walk lands every step, and
// once the hand lets go the wall is asked for nothing
TEST(WalkingMpcRun, APushThatFallsWithoutTheHandIsRecoveredWithIt) {
  engine::Scenario without = engine::loadScenario(sourcePath("scenarios/wall_recovery_0step.yaml"));
  without.output.log = false;
  without.controller.params["hand_contact"] = Eigen::VectorXd::Zero(1);
  SimLoop off(without);
  while (!off.finished()) off.tick();
  EXPECT_TRUE(off.fall().fell);

  engine::Scenario with = engine::loadScenario(sourcePath("scenarios/wall_recovery_0step.yaml"));
  with.output.log = false;
  SimLoop on(with);
  const control::Telemetry& tm = on.controller().telemetry();
  const int phase = signal(tm, "hand_phase"), force_ref = signal(tm, "hand_force_ref");
  double force_ref_after_release = 0.0;
  bool released = false;
  while (!on.finished()) {
    on.tick();
    released |= tm.values[phase] == 3.0;
    if (released && tm.values[phase] != 2.0) force_ref_after_release = std::max(force_ref_after_release, tm.values[force_ref]);
  }
  EXPECT_FALSE(on.fall().fell) << on.fall().reason;
  const std::optional<WalkingFigures> w = on.walkingFigures();
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->steps_landed, w->steps_planned);
  ASSERT_GE(w->hand_contacts_made, 1);
  EXPECT_TRUE(released);
  EXPECT_EQ(force_ref_after_release, 0.0);
  // the point touched is on the wall's face (y = 0.60 m), within the wall's extent
  const engine::ContactPointDef& p = with.world.contact_points.at(static_cast<size_t>(w->hand_contacts[0].point));
  EXPECT_NEAR(p.p_W.y(), 0.60, 1e-9);
  EXPECT_LE(std::abs(p.p_W.x()), 2.0);
}

// walking at 0.5 m/s (docs/hand.md sec. 13): 100 N for 0.2 s towards the wall at 4.5 s sends the
// hand, which touches about a second later, when the body has walked 0.2-0.3 m on. The arm's IK
// no longer reaches the held point from there, and the hand lets go at once: the held point lies
// behind the chest, the contact ends out_of_reach, and nothing is asked of the wall afterwards.
// With the rule off, the palm stays on the point while the body walks on, twice as long at least
struct WalkPastContact {
  bool made = false;
  WalkingFigures::HandContact contact;
  double chest_x_at_end = 0.0, point_x = 0.0;  // [m]
  double force_ref_after = 0.0;                // the largest force asked after it ended [N]
};

WalkPastContact walkPastTheWall(bool release_out_of_reach) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_recovery_walking.yaml"));
  s.output.log = false;
  s.pushes.at(0).start = 4.5;
  s.pushes.at(0).force = 100.0;
  s.pushes.at(0).duration = 0.2;
  s.pushes.at(0).direction_W = Eigen::Vector3d::UnitY();
  s.duration = 7.0;  // the contact and a second after it
  s.controller.params["hand_release_out_of_reach"] = Eigen::VectorXd::Constant(1, release_out_of_reach ? 1.0 : 0.0);
  SimLoop loop(s);
  const control::Telemetry& tm = loop.controller().telemetry();
  const int phase = signal(tm, "hand_phase"), force_ref = signal(tm, "hand_force_ref");
  const control::Model& m = loop.model();
  const int chest = m.frameIndex(s.world.trunk_frame);
  control::Data data(m);
  Eigen::VectorXd q(m.nq), v(m.nv);
  WalkPastContact out;
  double last_phase = 0.0;
  while (!loop.finished() && !loop.fall().fell) {
    loop.tick();
    const double ph = tm.values[phase];
    if (last_phase == 2.0 && ph != 2.0 && out.chest_x_at_end == 0.0) {
      loop.world().getState(q, v);
      control::forwardKinematics(m, data, q);
      out.chest_x_at_end = control::framePlacement(m, data, chest).translation().x();
    }
    if (out.chest_x_at_end != 0.0) out.force_ref_after = std::max(out.force_ref_after, tm.values[force_ref]);
    last_phase = ph;
  }
  const std::optional<WalkingFigures> w = loop.walkingFigures();
  if (w && !w->hand_contacts.empty()) {
    out.made = true;
    out.contact = w->hand_contacts[0];
    out.point_x = s.world.contact_points.at(static_cast<size_t>(out.contact.point)).p_W.x();
  }
  return out;
}

TEST(WalkingMpcRun, WalkingPastTheWallTheHandLetsGoWhenTheArmNoLongerReachesThePoint) {
  const WalkPastContact on = walkPastTheWall(true);
  ASSERT_TRUE(on.made);
  ASSERT_GT(on.contact.end, on.contact.start);
  EXPECT_STREQ(on.contact.ended_by, "out_of_reach");
  EXPECT_LT(on.point_x, on.chest_x_at_end) << "the body has walked past the point";
  EXPECT_EQ(on.force_ref_after, 0.0);
  const WalkPastContact off = walkPastTheWall(false);
  ASSERT_TRUE(off.made);
  EXPECT_NE(std::string(off.contact.ended_by), "out_of_reach");
  const double held_on = on.contact.end - on.contact.start;
  const double held_off = (off.contact.end < 0.0 ? 7.0 : off.contact.end) - off.contact.start;
  EXPECT_GE(held_off, 2.0 * held_on) << "on " << held_on << " s, off " << held_off << " s";
}

// the tip trigger (hand_tip_rate, docs/hand.md sec. 14): at 0 steps, 20 N s on the pelvis 0.2 s
// into the single support on the far foot tips the upper body over towards the wall while the
// CoM hardly moves. The slack passes its threshold only 0.4 s later and the arm, swung away by
// then, reaches nothing before the forearm meets the wall (a fall). The trunk's tip passes
// 0.5 1/s within 0.1 s of the push: the hand goes at once, touches the wall, and the walk
// recovers and lands every step
TEST(WalkingMpcRun, TheTipTriggerCatchesAFallTheSlackSeesTooLate) {
  struct Outcome {
    bool fell = false;
    std::string reason;
    WalkingFigures figures;
    double first_reach = -1.0;  // when the hand's phase first left idle [s]
  };
  const auto walk = [](double tip_rate) {
    engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_recovery_0step.yaml"));
    s.output.log = false;
    s.duration = 12.3;  // the plan's end and 2 s, as maxpush judges a walk
    EXPECT_EQ(s.pushes.size(), 1u);  // the scenario's own push, moved
    s.pushes.resize(1);
    s.pushes[0].link = "pelvis";
    s.pushes[0].p_L.setZero();
    s.pushes[0].start = 6.0;
    s.pushes[0].force = 200.0;  // [N] for 0.1 s: 20 N s
    s.controller.params["hand_tip_rate"] = Eigen::VectorXd::Constant(1, tip_rate);
    SimLoop loop(s);
    const control::Telemetry& tm = loop.controller().telemetry();
    const int phase = signal(tm, "hand_phase");
    Outcome out;
    while (!loop.finished()) {
      loop.tick();
      if (out.first_reach < 0.0 && tm.values[phase] != 0.0) out.first_reach = loop.time();
    }
    out.fell = loop.fall().fell;
    out.reason = loop.fall().reason;
    out.figures = loop.walkingFigures().value();
    return out;
  };
  const Outcome slack = walk(0.0);
  EXPECT_TRUE(slack.fell);
  EXPECT_NE(slack.reason.find("forearm"), std::string::npos) << slack.reason;
  EXPECT_EQ(slack.figures.hand_contacts.size(), 0u);
  const Outcome tip = walk(0.5);
  EXPECT_FALSE(tip.fell) << tip.reason;
  EXPECT_EQ(tip.figures.steps_landed, tip.figures.steps_planned);
  EXPECT_GE(tip.figures.hand_contacts.size(), 1u);
  EXPECT_GT(tip.first_reach, 6.0);
  EXPECT_LT(tip.first_reach, 6.25) << "the reach starts within a period or two of the push";
  EXPECT_GT(slack.first_reach, tip.first_reach + 0.3);
}

// hand_tip_reach (docs/hand.md secs. 14, 16): at 2 steps (the wall's face at 0.88 m) 8 N s on the
// chest 0.3 s before the double support tips the trunk past the trigger's 0.5 1/s at 5.7 s. Sent
// at any distance, the hand reaches for a point 0.5 m or more away, the task takes the chest
// after the palm and the lean grows to 0.75 rad. With the trigger held to candidates within
// 0.3 m of palm travel the hand stays at the side and the lean peaks near 0.23 rad. Both land
// every step
TEST(WalkingMpcRun, TheTipTriggerLeavesAFarWallAlone) {
  struct Outcome {
    bool fell = false;
    WalkingFigures figures;
    double first_reach = -1.0;  // [s]
    double max_lean = 0.0;      // [rad]
  };
  const auto walk = [](double tip_reach) {
    engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_recovery_2step.yaml"));
    s.output.log = false;
    s.duration = 12.3;
    EXPECT_EQ(s.pushes.size(), 1u);
    s.pushes.resize(1);
    s.pushes[0].p_L.setZero();
    s.pushes[0].start = 5.5;
    s.pushes[0].force = 80.0;  // [N] for 0.1 s
    s.controller.params["hand_tip_rate"] = Eigen::VectorXd::Constant(1, 0.5);
    s.controller.params["hand_tip_reach"] = Eigen::VectorXd::Constant(1, tip_reach);
    SimLoop loop(s);
    const control::Telemetry& tm = loop.controller().telemetry();
    const int phase = signal(tm, "hand_phase"), lean = signal(tm, "hand_tip_angle");
    Outcome out;
    while (!loop.finished()) {
      loop.tick();
      if (out.first_reach < 0.0 && tm.values[phase] != 0.0) out.first_reach = loop.time();
      out.max_lean = std::max(out.max_lean, tm.values[lean]);
    }
    out.fell = loop.fall().fell;
    out.figures = loop.walkingFigures().value();
    return out;
  };
  const Outcome any = walk(0.0);
  const Outcome near = walk(0.3);
  EXPECT_FALSE(any.fell);
  EXPECT_FALSE(near.fell);
  EXPECT_EQ(near.figures.steps_landed, near.figures.steps_planned);
  EXPECT_GT(any.first_reach, 5.5);
  EXPECT_LT(any.first_reach, 5.8);
  EXPECT_LT(near.first_reach, 0.0) << "the hand never left the side";
  EXPECT_GT(any.max_lean, 0.5);
  EXPECT_LT(near.max_lean, 0.3);
}

// the hand held out to the wall while idle (hand_ready_gap, docs/hand.md sec. 16): walking in place
// at 0 steps, unpushed, the palm goes out to 0.1 m off the nearest candidate (y = 0.50 m, the
// wall's face at 0.60) and stays within 2 cm of it while every step lands. Its task is on the
// arm's joints only: on every joint it rolled the chest into its 0.4 rad stop at each step as
// the pelvis swayed under the held palm. It never touches the wall and never reaches
TEST(WalkingMpcRun, TheReadyHandIsHeldOffTheWallWhileTheWalkGoesOn) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_recovery_0step.yaml"));
  s.output.log = false;
  s.pushes.clear();
  s.controller.params["hand_ready_gap"] = Eigen::VectorXd::Constant(1, 0.1);
  SimLoop loop(s);
  const control::Telemetry& tm = loop.controller().telemetry();
  const int phase = signal(tm, "hand_phase"), hand_y = signal(tm, "hand_y"), lean = signal(tm, "hand_tip_angle");
  double y_lo = 1e9, y_hi = -1e9, max_lean = 0.0;
  int moved = 0;
  while (!loop.finished()) {
    loop.tick();
    EXPECT_EQ(tm.values[phase], 0.0) << "at " << loop.time() << " s";
    max_lean = std::max(max_lean, std::abs(tm.values[lean]));
    if (loop.time() < 2.0) continue;
    y_lo = std::min(y_lo, tm.values[hand_y]);
    y_hi = std::max(y_hi, tm.values[hand_y]);
    ++moved;
  }
  EXPECT_FALSE(loop.fall().fell) << loop.fall().reason;
  const std::optional<WalkingFigures> w = loop.walkingFigures();
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->steps_landed, w->steps_planned);
  EXPECT_EQ(w->hand_reaches, 0);
  EXPECT_EQ(loop.maxWallForce(), 0.0);
  ASSERT_GT(moved, 0);
  EXPECT_GT(y_lo, 0.48) << "the palm 0.1 m off the face at 0.60 m";
  EXPECT_LT(y_hi, 0.52);
  EXPECT_LT(max_lean, 0.12) << "the chest upright [rad]";
}

// hand_ready_reach (0.5 m): at 2 steps (the wall's face at 0.88 m) the nearest candidate is 0.5 m
// or more of palm travel from the hanging palm, and the palm stays at the side until the last step
// (it goes out at 9.7 s; standing after it the trunk leans 0.2 rad: docs/hand.md sec. 16). The
// hand never reaches, the trunk stays within 0.05 rad of upright while the steps go on (0.027
// measured), and every step lands. Without the bound the palm is held out from the start at its
// full stretch and the lean reaches 0.055 rad; a held point kept after the reach check stopped
// finding any (the first version) tipped the trunk 0.3 rad, and the unpushed walk fell at 8.0 s
TEST(WalkingMpcRun, TheReadyHandDoesNotTipTheWalkBesideAFarWall) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_recovery_2step.yaml"));
  s.output.log = false;
  s.pushes.clear();
  s.controller.params["hand_ready_gap"] = Eigen::VectorXd::Constant(1, 0.05);
  s.controller.params["hand_tip_rate"] = Eigen::VectorXd::Constant(1, 0.5);
  s.controller.params["hand_tip_reach"] = Eigen::VectorXd::Constant(1, 0.3);
  SimLoop loop(s);
  const control::Telemetry& tm = loop.controller().telemetry();
  const int phase = signal(tm, "hand_phase"), lean = signal(tm, "hand_tip_angle"), steps = signal(tm, "steps_landed");
  const int ref_y = signal(tm, "hand_ref_y");
  int reaching = 0, held = 0;
  double max_lean = 0.0;
  while (!loop.finished()) {
    loop.tick();
    if (tm.values[steps] < 8.0) max_lean = std::max(max_lean, std::abs(tm.values[lean]));
    if (tm.values[steps] < 7.0) held += std::isfinite(tm.values[ref_y]) ? 1 : 0;
    reaching += tm.values[phase] != 0.0 ? 1 : 0;
  }
  EXPECT_FALSE(loop.fall().fell) << loop.fall().reason;
  const std::optional<WalkingFigures> w = loop.walkingFigures();
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->steps_planned, 8);
  EXPECT_EQ(w->steps_landed, w->steps_planned);
  EXPECT_EQ(reaching, 0);
  EXPECT_LT(max_lean, 0.05) << "the trunk's lean while walking [rad]";
  EXPECT_EQ(held, 0) << "ticks with the palm held out before the last step";
}

// the palm attitude task (docs/hand.md sec. 12) on the same 0-step push: over the reach the
// palm's normal turns from 1.5 rad off the wall's to 0.37 rad (what the wrist's stops leave),
// and the wall's largest force, the 1 ms impact of an edge of the hand of 699 N without the
// task, stays far below it (29 N measured, bound 150 N); the walk recovers and lands every step
TEST(WalkingMpcRun, ThePalmAttitudeTaskSoftensTheTouch) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/wall_recovery_0step.yaml"));
  s.output.log = false;
  s.controller.params["hand_palm_weight"] = Eigen::VectorXd::Constant(1, 0.3);
  SimLoop loop(s);
  const control::Telemetry& tm = loop.controller().telemetry();
  const int tilt = signal(tm, "hand_palm_tilt"), phase = signal(tm, "hand_phase");
  double first_tilt = std::nan(""), last_tilt = std::nan("");
  int reaching_ticks = 0;
  while (!loop.finished()) {
    loop.tick();
    if (tm.values[phase] == 1.0) {
      if (reaching_ticks++ == 0) first_tilt = tm.values[tilt];
      last_tilt = tm.values[tilt];
    }
  }
  EXPECT_FALSE(loop.fall().fell) << loop.fall().reason;
  const std::optional<WalkingFigures> w = loop.walkingFigures();
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->steps_landed, w->steps_planned);
  EXPECT_GE(w->hand_reaches, 1);
  EXPECT_GT(reaching_ticks, 100);  // it reached
  EXPECT_GT(first_tilt, 1.0);
  EXPECT_LT(last_tilt, 0.45);
  EXPECT_LT(loop.maxWallForce(), 150.0);
}

// mpc_step_timing adapt: a forward push of 21.5 N s just before the double support after the
// fourth step shows up in the measured CoM 0.5 s later (the ID-QP takes it with the trunk first)
// and quickens the step after the one in flight. The quickened step really swings for its new
// duration in Bullet, the walk goes on and lands every step, and the plan the walk reports is
// the retimed one. With the gait's fixed timing every swing lasts its second.
TEST(WalkingMpcRun, AQuickenedStepLandsOnItsNewTimeAndTheWalkGoesOn) {
  TempDir dir;
  const std::string push =
      "pushes:\n  - link: chest\n    point: [0.0, 0.0, 0.2]\n    direction: [1.0, 0.0, 0.0]\n"
      "    start: 5.6\n    profile: constant\n    force: 215\n    duration: 0.1\n";
  struct Walked {
    bool fell = false;
    WalkingFigures figures;
    std::vector<double> swing;  // each step's lift-off to touchdown [s]
    control::FootstepPlan live, reported;
  };
  const auto walk = [&](const std::string& name, const std::string& timing) {
    std::string yaml = walkYaml(8, 12.3, "mpc", push) + "  mpc_step_timing: " + timing + "\n";
    const std::string wall = "  wall:\n    position: [0.0, 0.65, 1.0]\n";
    yaml.replace(yaml.find(wall), wall.size(), "  wall:\n    enabled: false\n");  // forward: no wall needed
    SimLoop loop(engine::loadScenario(dir.write(name, yaml)));
    const auto* c = dynamic_cast<const control::WalkingController*>(&loop.controller());
    EXPECT_NE(c, nullptr);
    Walked w;
    w.swing.assign(8, -1.0);
    std::vector<double> liftoff(8, -1.0);
    int swinging = -1;
    while (!loop.finished()) {
      loop.tick();
      const int k = c->phase().swing_step;
      if (k != swinging) {
        if (swinging >= 0) w.swing[static_cast<size_t>(swinging)] = loop.time() - liftoff[static_cast<size_t>(swinging)];
        if (k >= 0) liftoff[static_cast<size_t>(k)] = loop.time();
        swinging = k;
      }
    }
    w.fell = loop.fall().fell;
    w.figures = loop.walkingFigures().value_or(WalkingFigures{});
    w.live = c->livePlan();
    w.reported = c->plan();
    return w;
  };
  const Walked fixed = walk("fixed.yaml", "fixed");
  EXPECT_EQ(fixed.figures.retimed_steps, 0);
  // (a foot pushed down early after the push may land up to 0.12 s before its time)
  for (size_t k = 0; k < fixed.swing.size(); ++k) {
    EXPECT_GT(fixed.swing[k], 0.85) << k;
    EXPECT_LT(fixed.swing[k], 1.1) << k;
  }

  const Walked adapted = walk("adapt.yaml", "adapt");
  EXPECT_FALSE(adapted.fell);
  EXPECT_EQ(adapted.figures.steps_landed, 8);
  EXPECT_GE(adapted.figures.retimed_steps, 1);
  int quick = 0;
  for (size_t k = 0; k < adapted.live.steps.size(); ++k) {
    const double planned = adapted.live.steps[k].single_support;
    EXPECT_EQ(adapted.reported.steps[k].single_support, planned) << k;
    EXPECT_GE(planned, 0.5 - 1e-12) << k;
    if (planned < 1.0) {
      ++quick;
      EXPECT_GT(k, 4u) << "the step in flight at the push, or an earlier one, cannot be retimed";
      EXPECT_NEAR(adapted.swing[k], planned, 0.1) << k;
    } else {
      EXPECT_GT(adapted.swing[k], 0.85) << k;
      EXPECT_LT(adapted.swing[k], 1.1) << k;
    }
  }
  EXPECT_GE(quick, 1);
}

TEST(WalkingMpcRun, BadMpcParametersAreScenarioErrorsNamingTheKey) {
  TempDir dir;
  const std::string yaml = walkYaml(2, 3.0, "mpc") + "  mpc_width_min: 0.3\n  mpc_width_max: 0.2\n";
  try {
    const engine::Scenario s = engine::loadScenario(dir.write("bad.yaml", yaml));
    SimLoop loop(s);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mpc_width_max"), std::string::npos) << e.what();
  }
  // the palm task's parameters are checked like the others
  const std::string palm = walkYaml(2, 3.0, "mpc") + "  hand_palm_tilt: 2.0\n";
  try {
    const engine::Scenario s = engine::loadScenario(dir.write("palm.yaml", palm));
    FAIL() << "accepted";
  } catch (const engine::ScenarioError& e) {  // the loader checks the spec's bounds, naming the line
    EXPECT_NE(std::string(e.what()).find("hand_palm_tilt"), std::string::npos) << e.what();
  }
  // the hand needs the MPC's slack and the ID-QP's hand task
  const std::string preview = walkYaml(2, 3.0, "preview") + "  hand_contact: on\n";
  try {
    const engine::Scenario s = engine::loadScenario(dir.write("hand.yaml", preview));
    SimLoop loop(s);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hand_contact"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::app
