// A spec's cases: ids in nested-loop order, the trees they load, shards that partition them,
// and axis keys checked against the scenario schema by the loader itself.
#include "app/sweep/sweep_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "engine/scenario/scenario_error.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using testing::sourcePath;
using testing::TempDir;

SweepSpec specOf(const TempDir& dir, const std::string& body, const std::string& scenario = "scenarios/stand.yaml") {
  return loadSweepSpec(dir.write("spec.yaml", "scenario: " + sourcePath(scenario) + "\n" + body));
}

std::string validationError(const SweepSpec& spec) {
  try {
    validateSweepAxes(spec);
  } catch (const engine::ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepCases, TheFirstAxisVariesSlowest) {
  const TempDir dir;
  const SweepSpec spec = specOf(dir, "axes:\n  - {key: duration, values: [1, 2]}\n  - {key: seed, values: [5, 6, 7]}\n");
  ASSERT_EQ(spec.case_count, 6u);
  const std::vector<std::vector<std::size_t>> expected = {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}};
  for (std::size_t id = 0; id < 6; ++id) EXPECT_EQ(caseValueIndices(spec, id), expected[id]) << id;
  const engine::Scenario s = loadCaseScenario(spec, 4);
  EXPECT_EQ(s.duration, 2.0);
  EXPECT_EQ(s.seed, 6u);
}

TEST(SweepCases, ShardsCoverEveryCaseExactlyOnce) {
  for (std::size_t cases : {0u, 1u, 7u, 24u}) {
    for (std::size_t n : {1u, 2u, 3u, 4u, 9u}) {
      std::vector<std::size_t> all;
      for (std::size_t i = 0; i < n; ++i) {
        const std::vector<std::size_t> shard = shardCases(cases, i, n);
        EXPECT_TRUE(std::is_sorted(shard.begin(), shard.end()));
        // shares differ by at most one case
        EXPECT_LE(shard.size(), cases / n + 1);
        EXPECT_GE(shard.size(), cases / n);
        all.insert(all.end(), shard.begin(), shard.end());
      }
      std::sort(all.begin(), all.end());
      std::vector<std::size_t> ids(cases);
      for (std::size_t k = 0; k < cases; ++k) ids[k] = k;
      EXPECT_EQ(all, ids) << cases << " cases in " << n << " shards";
    }
  }
  EXPECT_THROW(shardCases(4, 2, 2), std::invalid_argument);
  EXPECT_THROW(shardCases(4, 0, 0), std::invalid_argument);
}

TEST(SweepCases, PushAxesSetTheFirstPush) {
  const TempDir dir;
  // lqr_push_double_support: two 0.1 s constant pushes
  const SweepSpec spec = specOf(dir,
      "axes:\n"
      "  - {key: push.direction, values: [90, 225, [0, 0, -1]]}\n"
      "  - {key: push.magnitude, values: [4]}\n"
      "  - {key: push.start, values: [2.5]}\n"
      "  - {key: push.link, values: [pelvis]}\n",
      "scenarios/lqr_push_double_support.yaml");
  const engine::Scenario up = loadCaseScenario(spec, 0);
  // an angle on an axis is exactly on it, not cos(90 deg) = 6e-17
  EXPECT_EQ(up.pushes[0].direction_W, Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_DOUBLE_EQ(up.pushes[0].force * up.pushes[0].duration, 4.0);
  EXPECT_EQ(up.pushes[0].start, 2.5);
  EXPECT_EQ(up.pushes[0].link, "pelvis");
  EXPECT_EQ(up.pushes[1].force, 150.0);  // the second push is left alone
  const engine::Scenario diagonal = loadCaseScenario(spec, 1);
  EXPECT_NEAR(diagonal.pushes[0].direction_W.x(), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(diagonal.pushes[0].direction_W.y(), -std::sqrt(0.5), 1e-15);
  EXPECT_EQ(loadCaseScenario(spec, 2).pushes[0].direction_W, Eigen::Vector3d(0.0, 0.0, -1.0));
}

TEST(SweepCases, AGaitPhaseStartIsResolvedByTheLoader) {
  const TempDir dir;
  const SweepSpec spec = specOf(dir,
      "kind: max_impulse\n"
      "push: {link: chest, direction: [0, 1, 0], start: 1, duration: 0.1}\n"
      "axes:\n"
      "  - key: push.start\n"
      "    values: [{phase: left_single_support, fraction: 0.0, step: 1}, {phase: left_single_support, fraction: 0.5, step: 1}]\n",
      "scenarios/walk_in_place.yaml");
  const double t0 = loadCaseScenario(spec, 0).pushes.at(0).start;
  const double t1 = loadCaseScenario(spec, 1).pushes.at(0).start;
  // half of a 1.0 s single support later
  EXPECT_NEAR(t1 - t0, 0.5, 1e-12);
}

TEST(SweepCases, AKeyOutsideTheScenarioSchemaIsAnErrorAtTheAxis) {
  const TempDir dir;
  const std::string unknown = validationError(specOf(dir, "axes:\n  - {key: duration, values: [1]}\n  - {key: controller.gain, values: [1]}\n"));
  EXPECT_NE(unknown.find("spec.yaml:4:5: axes[1]: controller.gain = 1: "), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("controller.gain: unknown key"), std::string::npos) << unknown;
  // a value the loader refuses, found at the value that has it, not only at the first
  const std::string value = validationError(specOf(dir, "axes:\n  - {key: world.dt, values: [0.001, -1]}\n"));
  EXPECT_NE(value.find("spec.yaml:3:5: axes[0]: world.dt = -1: "), std::string::npos) << value;
  EXPECT_NE(value.find("world.dt: must be a period"), std::string::npos) << value;
  const std::string index = validationError(specOf(dir, "axes:\n  - {key: push.magnitude, values: [1]}\n"));
  EXPECT_NE(index.find("axes[0]: push.magnitude = 1: "), std::string::npos) << index;
  EXPECT_EQ(validationError(specOf(dir, "axes:\n  - {key: controller.kp, values: [100, 200]}\n")), "");
}

TEST(SweepCases, ShippedSweepsLoadEveryAxisValue) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sourcePath("sweeps"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    const SweepSpec spec = loadSweepSpec(entry.path().string());
    EXPECT_NO_THROW(validateSweepAxes(spec)) << entry.path();
    EXPECT_GE(spec.case_count, 2u) << entry.path();
  }
  EXPECT_GE(n, 2u);
}

// gait_time_planners.yaml's times run through one gait cycle in order
TEST(SweepCases, TheGaitTimesOfThePlannerSweepAscend) {
  const SweepSpec spec = loadSweepSpec(sourcePath("sweeps/gait_time_planners.yaml"));
  ASSERT_EQ(spec.axes.size(), 2u);
  double last = -1.0;
  for (std::size_t k = 0; k < spec.axes[1].values.size(); ++k) {
    const double t = loadCaseScenario(spec, k).pushes.at(0).start;
    EXPECT_GT(t, last) << "case " << k;
    last = t;
  }
}

// fig5_6.yaml is the thesis' experiment: 3 distances x hand off / on x 9 times, each case the
// shipped scenario of its distance with the searched push
TEST(SweepCases, Fig56IsTheThesisThreeDistancesWithAndWithoutTheHand) {
  const SweepSpec spec = loadSweepSpec(sourcePath("sweeps/fig5_6.yaml"));
  ASSERT_EQ(spec.case_count, 54u);
  const std::vector<double> face_y = {0.60, 0.72, 0.88};  // [m]
  for (std::size_t d = 0; d < 3; ++d) {
    const engine::Scenario shipped = engine::loadScenario(
        sourcePath("scenarios/wall_recovery_" + std::to_string(d) + "step.yaml"));
    for (std::size_t hand = 0; hand < 2; ++hand) {
      const std::size_t k = (d * 2 + hand) * 9 + 4;  // the double support's start
      const engine::Scenario c = loadCaseScenario(spec, k);
      EXPECT_NEAR(c.world.wall.p_WCenter.y() - 0.5 * c.world.wall.size.y(), face_y[d], 1e-12) << k;
      EXPECT_EQ(c.world.wall.p_WCenter, shipped.world.wall.p_WCenter) << k;
      EXPECT_EQ(c.controller.params.at("hand_contact")[0], static_cast<double>(hand)) << k;
      ASSERT_EQ(c.pushes.size(), 1u);
      EXPECT_NEAR(c.pushes[0].start, 5.8, 1e-12);
      EXPECT_EQ(c.world.contact_points.size(), shipped.world.contact_points.size());
      EXPECT_NEAR(c.world.contact_points[0].p_W.y(), shipped.world.contact_points[0].p_W.y(), 1e-12);
    }
  }
}

TEST(SweepCases, AxisValuesAsCsvText) {
  EXPECT_EQ(axisValueText(YAML::Node("0.5")), "0.5");
  EXPECT_EQ(axisValueText(YAML::Load("[0, 1, 0]")), "[0, 1, 0]");
  EXPECT_EQ(axisValueText(YAML::Load("{phase: double_support, fraction: 0.3}")), "{phase: double_support, fraction: 0.3}");
}

}  // namespace
}  // namespace pushsim::app
