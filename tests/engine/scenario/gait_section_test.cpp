#include "engine/scenario/gait_section.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

using pushsim::testing::TempDir;

// the stand posture's soles (docs/humanoid.md)
const control::SolePose2 kStand[2] = {{{0.0, 0.1}, 0.0}, {{0.0, -0.1}, 0.0}};

YamlNode gaitNode(const TempDir& dir, const std::string& yaml) {
  return YamlNode::loadFile(dir.write("s.yaml", yaml)).child("gait");
}

// the message of the ScenarioError from loading the gait section (and building its plan)
std::string gaitError(const std::string& yaml,
                      const std::optional<control::WallLine>& wall = std::nullopt) {
  TempDir dir;
  try {
    const YamlNode gait = gaitNode(dir, yaml);
    const control::GaitDef def = loadGaitSection(gait);
    makeScenarioFootstepPlan(gait, def, kStand, wall);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(GaitSection, AForwardWalkWithEveryKey) {
  TempDir dir;
  const YamlNode gait = gaitNode(dir,
                                 "gait:\n"
                                 "  pattern: forward\n"
                                 "  distance: 1.0\n"
                                 "  step_length: 0.25\n"
                                 "  step_width: 0.22\n"
                                 "  first_foot: right\n"
                                 "  single_support: 0.8\n"
                                 "  double_support: 0.2\n"
                                 "  start: 0.5\n"
                                 "  initial_double_support: 0.9\n"
                                 "  final_double_support: 1.1\n"
                                 "  wall_clearance: 0.3\n"
                                 "  reach: {forward: 0.3, backward: 0.2, width_min: 0.12, "
                                 "width_max: 0.4, yaw_max: 0.5}\n");
  const control::GaitDef def = loadGaitSection(gait);
  EXPECT_EQ(def.pattern, control::GaitPattern::Forward);
  ASSERT_TRUE(def.distance.has_value());
  EXPECT_DOUBLE_EQ(*def.distance, 1.0);
  EXPECT_DOUBLE_EQ(def.step_length, 0.25);
  EXPECT_DOUBLE_EQ(*def.step_width, 0.22);
  EXPECT_EQ(def.first_foot, control::FirstFoot::Right);
  EXPECT_DOUBLE_EQ(def.single_support, 0.8);
  EXPECT_DOUBLE_EQ(def.double_support, 0.2);
  EXPECT_DOUBLE_EQ(def.start, 0.5);
  EXPECT_DOUBLE_EQ(def.initial_double_support, 0.9);
  EXPECT_DOUBLE_EQ(def.final_double_support, 1.1);
  EXPECT_DOUBLE_EQ(def.wall_clearance, 0.3);
  EXPECT_DOUBLE_EQ(def.reach.forward, 0.3);
  EXPECT_DOUBLE_EQ(def.reach.yaw_max, 0.5);
  const control::FootstepPlan plan = makeScenarioFootstepPlan(gait, def, kStand, std::nullopt);
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_EQ(plan.steps[0].side, control::Side::Right);
  EXPECT_NEAR(plan.steps.back().target.p_W.x(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(plan.t_start, 0.5);
}

TEST(GaitSection, MinimalSectionsGetTheDefaults) {
  TempDir dir;
  const control::GaitDef def = loadGaitSection(gaitNode(dir, "gait: {pattern: in_place, steps: 6}\n"));
  const control::GaitDef defaults = control::defaultGaitDef();
  EXPECT_EQ(def.steps, 6);
  EXPECT_DOUBLE_EQ(def.single_support, defaults.single_support);
  EXPECT_DOUBLE_EQ(def.double_support, defaults.double_support);
  EXPECT_DOUBLE_EQ(def.wall_clearance, 0.35);
  EXPECT_FALSE(def.step_width.has_value());
  const control::GaitDef turn =
      loadGaitSection(gaitNode(dir, "gait: {pattern: turn_left, steps: 4, turn: 0.3, turn_radius: 0.2}\n"));
  EXPECT_DOUBLE_EQ(turn.turn, 0.3);
  EXPECT_DOUBLE_EQ(turn.turn_radius, 0.2);
}

TEST(GaitSection, AnExplicitListInTheStartFrame) {
  TempDir dir;
  const YamlNode gait = gaitNode(dir,
                                 "gait:\n"
                                 "  pattern: list\n"
                                 "  double_support: 0.2\n"
                                 "  steps:\n"
                                 "    - {side: left, x: 0.2, y: 0.1}\n"
                                 "    - {side: right, x: 0.2, y: -0.1, yaw: 0.1, single_support: 0.7, "
                                 "double_support: 0.0}\n");
  const control::GaitDef def = loadGaitSection(gait);
  ASSERT_EQ(def.list.size(), 2u);
  EXPECT_EQ(def.list[1].side, control::Side::Right);
  EXPECT_DOUBLE_EQ(def.list[1].target_Start.yaw, 0.1);
  // the robot standing at (1, 2) facing +y: the list follows it
  const control::SolePose2 moved[2] = {{{0.9, 2.0}, M_PI / 2.0}, {{1.1, 2.0}, M_PI / 2.0}};
  const control::FootstepPlan plan = makeScenarioFootstepPlan(gait, def, moved, std::nullopt);
  EXPECT_NEAR(plan.steps[0].target.p_W.x(), 0.9, 1e-12);
  EXPECT_NEAR(plan.steps[0].target.p_W.y(), 2.2, 1e-12);
  EXPECT_DOUBLE_EQ(plan.steps[0].double_support, 0.2);
  EXPECT_DOUBLE_EQ(plan.steps[1].single_support, 0.7);
  EXPECT_DOUBLE_EQ(plan.steps[1].double_support, 0.0);
}

TEST(GaitSection, WrongTypesNameTheKeyAndItsPlace) {
  const std::string e1 = gaitError("gait:\n  pattern: in_place\n  steps: many\n");
  EXPECT_TRUE(has(e1, "s.yaml:3:10: gait.steps: expected an integer")) << e1;
  const std::string e2 = gaitError("gait:\n  pattern: forward\n  steps: 3\n  step_length: [0.1]\n");
  EXPECT_TRUE(has(e2, "s.yaml:4:16: gait.step_length: expected a number")) << e2;
  const std::string e3 = gaitError("gait:\n  pattern: walk\n  steps: 3\n");
  EXPECT_TRUE(has(e3, "s.yaml:2:12: gait.pattern: expected in_place, forward")) << e3;
  const std::string e4 = gaitError("gait: [1, 2]\n");
  EXPECT_TRUE(has(e4, "gait: expected a map")) << e4;
  const std::string e5 = gaitError("gait:\n  pattern: list\n  steps:\n    - {side: middle, x: 0, y: 0}\n");
  EXPECT_TRUE(has(e5, "s.yaml:4:14: gait.steps[0].side: expected left or right")) << e5;
  const std::string e6 = gaitError("gait:\n  pattern: list\n  steps: 4\n");
  EXPECT_TRUE(has(e6, "gait.steps: pattern list expects a list of steps")) << e6;
  const std::string e7 = gaitError("gait:\n  pattern: forward\n  steps:\n    - {side: left, x: 0, y: 0}\n");
  EXPECT_TRUE(has(e7, "gait.steps: a list of steps needs pattern: list")) << e7;
  const std::string e8 = gaitError("gait:\n  pattern: in_place\n  steps: 2\n  first_foot: both\n");
  EXPECT_TRUE(has(e8, "s.yaml:4:15: gait.first_foot: expected auto, left or right")) << e8;
}

TEST(GaitSection, UnknownAndInapplicableKeys) {
  const std::string e1 = gaitError("gait:\n  pattern: in_place\n  steps: 2\n  stepz: 3\n");
  EXPECT_TRUE(has(e1, "s.yaml:4:3: gait.stepz: unknown key")) << e1;
  const std::string e2 = gaitError("gait:\n  pattern: in_place\n  steps: 2\n  step_length: 0.2\n");
  EXPECT_TRUE(has(e2, "s.yaml:4:16: gait.step_length: does not apply to pattern in_place")) << e2;
  const std::string e3 = gaitError("gait:\n  pattern: forward\n  steps: 2\n  turn: 0.2\n");
  EXPECT_TRUE(has(e3, "gait.turn: does not apply to pattern forward")) << e3;
  const std::string e4 = gaitError("gait:\n  pattern: list\n  first_foot: left\n  steps: []\n");
  EXPECT_TRUE(has(e4, "gait.first_foot: does not apply to pattern list")) << e4;
  const std::string e5 =
      gaitError("gait:\n  pattern: list\n  steps:\n    - {side: left, x: 0, y: 0.1, z: 0}\n");
  EXPECT_TRUE(has(e5, "gait.steps[0].z: unknown key")) << e5;
  const std::string e6 = gaitError("gait:\n  pattern: forward\n  steps: 2\n  reach: {sideways: 1}\n");
  EXPECT_TRUE(has(e6, "gait.reach.sideways: unknown key")) << e6;
  const std::string e7 = gaitError("gait:\n  steps: 2\n");
  EXPECT_TRUE(has(e7, "gait: missing required key 'pattern'")) << e7;
}

TEST(GaitSection, StepCountsAndDistances) {
  const std::string e1 = gaitError("gait:\n  pattern: forward\n  steps: 3\n  distance: 1.0\n");
  EXPECT_TRUE(has(e1, "s.yaml:4:13: gait.distance: give steps or distance, not both")) << e1;
  const std::string e2 = gaitError("gait:\n  pattern: forward\n");
  EXPECT_TRUE(has(e2, "s.yaml:2:3: gait: pattern forward needs steps or distance")) << e2;
  const std::string e3 = gaitError("gait:\n  pattern: sideways_left\n  steps: 3\n");
  EXPECT_TRUE(has(e3, "s.yaml:3:10: gait.steps: sideways_left goes in pairs")) << e3;
  const std::string e4 = gaitError("gait:\n  pattern: in_place\n  steps: -2\n");
  EXPECT_TRUE(has(e4, "gait.steps: must be in 1..1000, got -2")) << e4;
  const std::string e5 = gaitError("gait:\n  pattern: list\n  steps: []\n");
  EXPECT_TRUE(has(e5, "gait.steps: the list has no steps")) << e5;
}

TEST(GaitSection, NegativeTimesAndBadRangesAreReportedAtTheirKey) {
  const std::string e1 = gaitError("gait:\n  pattern: in_place\n  steps: 2\n  single_support: -1\n");
  EXPECT_TRUE(has(e1, "s.yaml:4:19: gait.single_support: must be finite and > 0 [s], got -1")) << e1;
  const std::string e2 = gaitError("gait:\n  pattern: in_place\n  steps: 2\n  start: -0.5\n");
  EXPECT_TRUE(has(e2, "s.yaml:4:10: gait.start: must be finite and >= 0 [s]")) << e2;
  const std::string e3 = gaitError(
      "gait:\n  pattern: list\n  steps:\n    - {side: left, x: 0, y: 0.1}\n"
      "    - {side: right, x: 0, y: -0.1, double_support: -0.1}\n");
  EXPECT_TRUE(has(e3, "s.yaml:5:52: gait.steps[1].double_support: must be finite and >= 0")) << e3;
  const std::string e4 = gaitError("gait:\n  pattern: forward\n  steps: 2\n  reach: {width_min: 0.5}\n");
  // width_max keeps its default, so the message names it at the reach node
  EXPECT_TRUE(has(e4, "s.yaml:4:10: gait.reach: reach.width_max: must be greater than width_min"))
      << e4;
  const std::string e5 = gaitError("gait:\n  pattern: forward\n  steps: 2\n  step_length: .nan\n");
  EXPECT_TRUE(has(e5, "gait.step_length: expected a number")) << e5;
}

TEST(GaitSection, AListStepTooFarIsReportedAtThatStep) {
  const std::string e = gaitError(
      "gait:\n  pattern: list\n  steps:\n    - {side: left, x: 0.2, y: 0.1}\n"
      "    - {side: right, x: 0.7, y: -0.1}\n");
  EXPECT_TRUE(has(e, "s.yaml:5:7: gait.steps[1]: step 1 (right): lands 0.5 m ahead of the left "
                     "stance sole, more than reach.forward 0.35 m"))
      << e;
}

TEST(GaitSection, AGeneratedStepNearTheWallIsReportedAtTheGaitNode) {
  // the scenarios' default wall: a 0.1 m thick box centred at y = 0.65, face at y = 0.6
  WallDef wall;
  const std::optional<control::WallLine> line = wallLineFacing(wall, Eigen::Vector2d::Zero());
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(line->p_W.y(), 0.6, 1e-12);
  EXPECT_NEAR(line->n_W.y(), -1.0, 1e-12);
  const std::string e =
      gaitError("gait:\n  pattern: sideways_left\n  steps: 4\n  step_length: 0.1\n", line);
  EXPECT_TRUE(has(e, "s.yaml:2:3: gait: step 2 (left): lands 0.3 m from the wall's face, less "
                     "than wall_clearance 0.35 m"))
      << e;
  // a smaller clearance lets the same walk through
  TempDir dir;
  const YamlNode gait =
      gaitNode(dir, "gait: {pattern: sideways_left, steps: 4, step_length: 0.1, wall_clearance: 0.25}\n");
  EXPECT_EQ(makeScenarioFootstepPlan(gait, loadGaitSection(gait), kStand, line).steps.size(), 4u);
}

TEST(GaitSection, TheWallLineFacesTheRobotFromEitherSideAndAnyYaw) {
  WallDef wall;
  wall.p_WCenter = Eigen::Vector3d(1.0, 0.0, 1.0);
  wall.yaw = M_PI / 2.0;  // the wall runs along y, 0.1 m thick along x
  const auto in_front = wallLineFacing(wall, Eigen::Vector2d::Zero());
  ASSERT_TRUE(in_front.has_value());
  EXPECT_NEAR(in_front->p_W.x(), 0.95, 1e-12);
  EXPECT_NEAR(in_front->n_W.x(), -1.0, 1e-12);
  EXPECT_NEAR(control::wallDistance(*in_front, Eigen::Vector2d::Zero()), 0.95, 1e-12);
  const auto behind = wallLineFacing(wall, Eigen::Vector2d(2.0, 0.0));
  EXPECT_NEAR(behind->p_W.x(), 1.05, 1e-12);
  EXPECT_NEAR(behind->n_W.x(), 1.0, 1e-12);
  wall.enabled = false;
  EXPECT_FALSE(wallLineFacing(wall, Eigen::Vector2d::Zero()).has_value());
}

}  // namespace
}  // namespace pushsim::engine
