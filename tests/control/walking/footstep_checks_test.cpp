#include "control/walking/footstep_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::standStart;
using Kind = FootstepViolationKind;

// the default wall of the scenarios: beside the robot's left, face at y = 0.6, free side -y
WallLine leftWall(double y_face = 0.6) { return {{0.0, y_face}, {0.0, -1.0}}; }

FootstepPlan listPlan(std::vector<Footstep> steps) {
  const auto start = standStart();
  return explicitFootstepPlan(start.data(), std::move(steps), GaitTiming{});
}

Footstep step(Side side, double x, double y, double yaw = 0.0) { return {side, {{x, y}, yaw}, 1.0, 0.1}; }

std::vector<FootstepViolation> check(const FootstepPlan& plan,
                                     const std::optional<WallLine>& wall = std::nullopt) {
  return checkFootstepPlan(plan, FootstepCheckDef{}, wall);
}

TEST(FootstepChecks, WallDistanceIsSignedAlongTheNormal) {
  const WallLine wall = leftWall();
  EXPECT_DOUBLE_EQ(wallDistance(wall, {3.0, 0.1}), 0.5);
  EXPECT_NEAR(wallDistance(wall, {0.0, 0.7}), -0.1, 1e-15);
}

TEST(FootstepChecks, AnOrdinaryWalkBesideTheWallPasses) {
  const auto start = standStart();
  const FootstepPlan plan = walkStraight(start.data(), 5, 0.25, 0.2, Side::Left, GaitTiming{});
  EXPECT_TRUE(check(plan, leftWall()).empty());
  EXPECT_NO_THROW(requireValidFootstepPlan(plan, FootstepCheckDef{}, leftWall()));
}

TEST(FootstepChecks, AStepTooCloseToTheWallIsNamedWithItsDistance) {
  const auto start = standStart();
  // sideways towards the wall: the left foot lands at y = 0.2, then 0.3 (0.3 m from the face)
  const FootstepPlan plan = walkSideways(start.data(), 4, 0.1, 0.2, Side::Left, Side::Left, {});
  const std::vector<FootstepViolation> found = check(plan, leftWall());
  ASSERT_EQ(found.size(), 1u);
  const FootstepViolation& v = found[0];
  EXPECT_EQ(v.kind, Kind::WallClearance);
  EXPECT_EQ(v.step, 2);
  EXPECT_EQ(v.side, Side::Left);
  EXPECT_NEAR(v.value, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(v.limit, 0.35);
  EXPECT_EQ(v.message, "step 2 (left): lands 0.3 m from the wall's face, less than wall_clearance 0.35 m");
  try {
    requireValidFootstepPlan(plan, FootstepCheckDef{}, leftWall());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), v.message);
  }
  // without a wall there is nothing to clear
  EXPECT_TRUE(check(plan).empty());
}

TEST(FootstepChecks, TheStartingFeetAreReportedAsTheStart) {
  const FootstepPlan plan = listPlan({step(Side::Right, 0.0, -0.1)});
  const std::vector<FootstepViolation> found = check(plan, leftWall(0.4));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].step, kPlanStart);
  EXPECT_EQ(found[0].side, Side::Left);
  EXPECT_EQ(found[0].message,
            "start (left): stands 0.3 m from the wall's face, less than wall_clearance 0.35 m");
}

TEST(FootstepChecks, ALandingBehindTheWallsFaceSaysSo) {
  const FootstepPlan plan = listPlan({step(Side::Left, 0.0, 0.7)});
  const std::vector<FootstepViolation> found = check(plan, leftWall());
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0].kind, Kind::WallClearance);
  EXPECT_NEAR(found[0].value, -0.1, 1e-12);
  EXPECT_NE(found[0].message.find("(behind it)"), std::string::npos) << found[0].message;
}

TEST(FootstepChecks, EachReachLimitIsCaughtWithTheStepAndTheNumber) {
  struct Case {
    Footstep step;
    Kind kind;
    double value;
    const char* text;
  };
  // the first step's stance is the right sole at (0, -0.1)
  const Case cases[] = {
      {step(Side::Left, 0.40, 0.1), Kind::TooFarForward, 0.40,
       "step 0 (left): lands 0.4 m ahead of the right stance sole, more than reach.forward 0.35 m"},
      {step(Side::Left, -0.30, 0.1), Kind::TooFarBackward, 0.30,
       "step 0 (left): lands 0.3 m behind the right stance sole, more than reach.backward 0.25 m"},
      {step(Side::Left, 0.0, 0.03), Kind::TooNarrow, 0.13,
       "step 0 (left): lands 0.13 m to the left of the right stance sole, less than reach.width_min "
       "0.14 m"},
      {step(Side::Left, 0.0, -0.2), Kind::TooNarrow, -0.1,
       "step 0 (left): lands -0.1 m to the left of the right stance sole, less than reach.width_min "
       "0.14 m (the feet cross)"},
      {step(Side::Left, 0.0, 0.5), Kind::TooWide, 0.6,
       "step 0 (left): lands 0.6 m to the left of the right stance sole, more than reach.width_max "
       "0.45 m"},
      {step(Side::Left, 0.0, 0.1, -0.7), Kind::TooMuchYaw, -0.7,
       "step 0 (left): lands turned -0.7 rad from the right stance sole, more than reach.yaw_max "
       "0.6 rad"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const std::vector<FootstepViolation> found = check(listPlan({c.step}));
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].kind, c.kind);
    EXPECT_EQ(found[0].step, 0);
    EXPECT_EQ(found[0].side, Side::Left);
    EXPECT_NEAR(found[0].value, c.value, 1e-12);
    EXPECT_EQ(found[0].message, c.text);
  }
}

TEST(FootstepChecks, TheRightFootIsMirrored) {
  // the right foot must land to the right of the left stance sole at (0, 0.1)
  EXPECT_TRUE(check(listPlan({step(Side::Right, 0.1, -0.1)})).empty());
  const auto narrow = check(listPlan({step(Side::Right, 0.0, -0.03)}));
  ASSERT_EQ(narrow.size(), 1u);
  EXPECT_EQ(narrow[0].kind, Kind::TooNarrow);
  EXPECT_NEAR(narrow[0].value, 0.13, 1e-12);
  EXPECT_EQ(narrow[0].message,
            "step 0 (right): lands 0.13 m to the right of the left stance sole, less than "
            "reach.width_min 0.14 m");
  const auto wide = check(listPlan({step(Side::Right, 0.0, -0.5)}));
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_EQ(wide[0].kind, Kind::TooWide);
}

TEST(FootstepChecks, ReachIsMeasuredFromTheStanceSoleOfThatMoment) {
  // 0.6 m from the start, but 0.3 m from where the left foot stands when the right one lands
  EXPECT_TRUE(check(listPlan({step(Side::Left, 0.3, 0.1), step(Side::Right, 0.6, -0.1)})).empty());
  // in a turned stance sole's frame: the left sole turns 0.5 rad in place, then the right one
  // lands 0.3 m ahead along that heading and 0.2 m to its right: within reach of it, though
  // seen from an unturned sole it would land too far ahead and too close
  const double yaw = 0.5;
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d to_right(std::sin(yaw), -std::cos(yaw));
  const Eigen::Vector2d p_right = Eigen::Vector2d(0.0, 0.1) + 0.3 * heading + 0.2 * to_right;
  const Footstep turned_right = step(Side::Right, p_right.x(), p_right.y(), yaw);
  EXPECT_TRUE(check(listPlan({step(Side::Left, 0.0, 0.1, yaw), turned_right})).empty());
  const auto unturned = check(listPlan({step(Side::Left, 0.0, 0.1, 0.0), turned_right}));
  ASSERT_EQ(unturned.size(), 2u);
  EXPECT_EQ(unturned[0].kind, Kind::TooFarForward);
  EXPECT_EQ(unturned[1].kind, Kind::TooNarrow);
  // the same foot twice: the stance is still the right sole, so the second step's reach
  // counts from it, not from the first step's target
  const auto twice = check(listPlan({step(Side::Left, 0.3, 0.1), step(Side::Left, 0.6, 0.1)}));
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_EQ(twice[0].step, 1);
  EXPECT_EQ(twice[0].kind, Kind::TooFarForward);
  EXPECT_NEAR(twice[0].value, 0.6, 1e-12);
}

TEST(FootstepChecks, TimingsAndNumbersAreChecked) {
  FootstepPlan plan = listPlan({step(Side::Left, 0.1, 0.1), step(Side::Right, 0.2, -0.1)});
  plan.steps[1].single_support = 0.0;
  plan.steps[0].double_support = -0.1;
  plan.initial_double_support = 0.0;
  std::vector<FootstepViolation> found = check(plan);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].kind, Kind::TransferTime);
  EXPECT_EQ(found[0].message, "plan: initial_double_support 0 s must be finite and > 0");
  EXPECT_EQ(found[1].kind, Kind::DoubleSupport);
  EXPECT_EQ(found[1].message, "step 0 (left): double_support -0.1 s must be finite and >= 0");
  EXPECT_EQ(found[2].kind, Kind::SingleSupport);
  EXPECT_EQ(found[2].step, 1);
  EXPECT_EQ(found[2].side, Side::Right);
  // the timing checks alone find the same
  const std::vector<FootstepViolation> timings = checkFootstepTimings(plan);
  ASSERT_EQ(timings.size(), found.size());
  for (std::size_t i = 0; i < found.size(); ++i) EXPECT_EQ(timings[i].message, found[i].message);

  FootstepPlan nan_plan = listPlan({step(Side::Left, 0.1, 0.1)});
  nan_plan.steps[0].target.p_W.x() = std::numeric_limits<double>::quiet_NaN();
  found = check(nan_plan, leftWall());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, Kind::NotFinite);
  EXPECT_EQ(found[0].step, 0);

  FootstepPlan empty = nan_plan;
  empty.steps.clear();
  found = check(empty);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, Kind::NoSteps);
  EXPECT_EQ(found[0].message, "plan: has no steps");
}

TEST(FootstepChecks, InvalidDefsAndWallsThrow) {
  const FootstepPlan plan = listPlan({step(Side::Left, 0.1, 0.1)});
  FootstepCheckDef def;
  def.reach.width_max = 0.1;
  EXPECT_THROW(checkFootstepPlan(plan, def, std::nullopt), std::invalid_argument);
  EXPECT_FALSE(stepReachDefProblems(def.reach).empty());
  EXPECT_EQ(stepReachDefProblems(def.reach).front().field, "reach.width_max");
  def = FootstepCheckDef{};
  def.wall_clearance = -1.0;
  EXPECT_THROW(checkFootstepPlan(plan, def, std::nullopt), std::invalid_argument);
  EXPECT_THROW(checkFootstepPlan(plan, FootstepCheckDef{}, WallLine{{0.0, 0.6}, {0.0, -2.0}}),
               std::invalid_argument);
  EXPECT_TRUE(stepReachDefProblems(StepReachDef{}).empty());
}

// A p <= b says the same as the position checks, for either foot and any stance pose
TEST(FootstepChecks, ReachPolygonHalfPlanesAgreeWithTheChecks) {
  const StepReachDef reach;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  const SolePose2 stance_poses[] = {{{0.0, 0.0}, 0.0}, {{0.4, -1.2}, 2.5}};
  for (const SolePose2& X_WS : stance_poses) {
    for (Side swing : {Side::Left, Side::Right}) {
      const StepReachPolygon poly = stepReachPolygon(reach, swing);
      const StepReachPolygon world = stepReachPolygonWorld(reach, swing, X_WS);
      for (int i = 0; i < 2000; ++i) {
        const Eigen::Vector2d p_S(u(rng), u(rng));
        const Eigen::Vector2d p_W = X_WS.toWorld(p_S);
        const bool inside = ((poly.A * p_S - poly.b).array() <= 0.0).all();
        EXPECT_EQ(inside, ((world.A * p_W - world.b).array() <= 1e-12).all());
        // the checks, with the stance foot placed at X_WS
        FootstepPlan plan;
        plan.start[index(otherSide(swing))] = X_WS;
        plan.start[index(swing)] = X_WS;
        plan.steps = {{swing, {p_W, X_WS.yaw}, 1.0, 0.1}};
        const bool passes = checkFootstepPlan(plan, FootstepCheckDef{}, std::nullopt).empty();
        const double width = (swing == Side::Left ? 1.0 : -1.0) * p_S.y();
        const double margin = std::min({reach.forward - p_S.x(), reach.backward + p_S.x(),
                                        width - reach.width_min, reach.width_max - width});
        if (std::abs(margin) > 1e-9) {
          EXPECT_EQ(passes, inside) << p_S.transpose();
        }
      }
    }
  }
  // the right foot's polygon is the left one's mirror image
  const StepReachPolygon l = stepReachPolygon(reach, Side::Left);
  const StepReachPolygon r = stepReachPolygon(reach, Side::Right);
  EXPECT_TRUE(r.A.col(0) == l.A.col(0));
  EXPECT_TRUE(r.A.col(1) == -l.A.col(1));
  EXPECT_TRUE(r.b == l.b);
}

TEST(FootstepChecks, NumbersInMessagesAreShort) {
  EXPECT_EQ(formatNumber(0.31), "0.31");
  EXPECT_EQ(formatNumber(0.35), "0.35");
  EXPECT_EQ(formatNumber(1.0), "1");
  EXPECT_EQ(formatNumber(-0.125), "-0.125");
  EXPECT_EQ(formatNumber(0.349999), "0.35");
  EXPECT_EQ(formatNumber(-0.00001), "0");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
}

TEST(FootstepChecks, KindNamesAreDistinct) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(Kind::TooMuchYaw); ++k) {
    names.insert(toString(static_cast<Kind>(k)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(Kind::TooMuchYaw) + 1);
  EXPECT_EQ(names.count("unknown"), 0u);
}

}  // namespace
}  // namespace pushsim::control
