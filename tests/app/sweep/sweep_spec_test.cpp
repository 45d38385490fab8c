// Sweep specs: what they expand to, and their errors in the scenarios' style (file:line:col
// and the key, before anything runs).
#include "app/sweep/sweep_spec.hpp"

#include <gtest/gtest.h>

#include "engine/scenario/scenario_error.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using testing::sourcePath;
using testing::TempDir;

std::string specText(const std::string& body) {
  return "scenario: " + sourcePath("scenarios/stand.yaml") + "\n" + body;
}

// the message of the ScenarioError the spec raises, or "" if it loads
std::string errorOf(const TempDir& dir, const std::string& body) {
  try {
    loadSweepSpec(dir.write("spec.yaml", specText(body)));
  } catch (const engine::ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, ValuesRangesAndSamplesMultiplyIntoCases) {
  const TempDir dir;
  const SweepSpec spec = loadSweepSpec(dir.write("spec.yaml", specText(
      "axes:\n"
      "  - {key: controller.type, values: [pd_posture, pd_diag]}\n"
      "  - {key: duration, range: {from: 0.1, to: 0.3, step: 0.1}}\n"
      "  - {key: controller.kp, name: kp, random: {count: 4, min: 100, max: 900}}\n")));
  ASSERT_EQ(spec.axes.size(), 3u);
  EXPECT_EQ(spec.case_count, 2u * 3u * 4u);
  EXPECT_EQ(spec.kind, CaseKind::Run);
  EXPECT_EQ(spec.axes[2].column, "kp");
  // from + k step, the last value `to` itself rather than 0.1 + 0.1 + 0.1
  ASSERT_EQ(spec.axes[1].values.size(), 3u);
  EXPECT_EQ(spec.axes[1].values[0].Scalar(), "0.1");
  EXPECT_EQ(spec.axes[1].values[1].Scalar(), "0.2");
  EXPECT_EQ(spec.axes[1].values[2].Scalar(), "0.3");
  for (const YAML::Node& v : spec.axes[2].values) {
    const double x = v.as<double>();
    EXPECT_GE(x, 100.0);
    EXPECT_LT(x, 900.0);
  }
  // the default outputs of a run case
  ASSERT_EQ(spec.outputs.size(), 4u);
  EXPECT_EQ(spec.outputs[0].field, "fell");
}

TEST(SweepSpec, SamplesDependOnTheSeedOnly) {
  const TempDir dir;
  auto samples = [&](int seed) {
    const SweepSpec s = loadSweepSpec(dir.write("spec.yaml", specText(
        "seed: " + std::to_string(seed) + "\naxes:\n  - {key: duration, random: {count: 5, min: 1, max: 2}}\n")));
    std::vector<std::string> out;
    for (const YAML::Node& v : s.axes[0].values) out.push_back(v.Scalar());
    return out;
  };
  EXPECT_EQ(samples(3), samples(3));
  EXPECT_NE(samples(3), samples(4));
}

TEST(SweepSpec, MaxImpulseReplacesThePushesWithItsPush) {
  const TempDir dir;
  const SweepSpec spec = loadSweepSpec(dir.write("spec.yaml", specText(
      "kind: max_impulse\n"
      "push: {link: chest, point: [0, 0, 0.2], direction: [1, 0, 0], start: 0.5, duration: 0.1}\n"
      "search: {max_impulse: 30, tolerance: 2, settle: 1}\n"
      "axes:\n  - {key: push.direction, range: {from: 0, to: 270, step: 90}}\n")));
  EXPECT_EQ(spec.kind, CaseKind::MaxImpulse);
  EXPECT_EQ(spec.case_count, 4u);
  EXPECT_EQ(spec.search.max_impulse, 30.0);
  EXPECT_EQ(spec.search.threads, 1);  // one trial at a time: the bracket cannot depend on the machine
  ASSERT_EQ(spec.scenario_tree["pushes"].size(), 1u);
  EXPECT_EQ(spec.scenario_tree["pushes"][0]["force"].as<double>(), 0.0);
  EXPECT_EQ(spec.axes[0].target, AxisTarget::PushDirection);
}

TEST(SweepSpec, ErrorsNameTheLineColumnAndKey) {
  const TempDir dir;
  // the spec's first line is the scenario, so the body starts at line 2
  EXPECT_NE(errorOf(dir, "kind: walk\n").find("spec.yaml:2:7: kind: expected run or max_impulse"), std::string::npos)
      << errorOf(dir, "kind: walk\n");
  EXPECT_NE(errorOf(dir, "axis: []\n").find("spec.yaml:2:1: axis: unknown key"), std::string::npos);
  const std::string no_values = errorOf(dir, "axes:\n  - {key: duration}\n");
  EXPECT_NE(no_values.find("spec.yaml:3:5: axes[0]: give exactly one of values"), std::string::npos) << no_values;
  const std::string step = errorOf(dir, "axes:\n  - {key: duration, range: {from: 1, to: 2, step: -1}}\n");
  EXPECT_NE(step.find("spec.yaml:3:51: axes[0].range.step"), std::string::npos) << step;
  const std::string path = errorOf(dir, "axes:\n  - {key: \"pushes[x]\", values: [1]}\n");
  EXPECT_NE(path.find("spec.yaml:3:11: axes[0].key: key path 'pushes[x]'"), std::string::npos) << path;
  const std::string column = errorOf(dir, "axes:\n  - {key: duration, values: [1]}\n  - {key: seed, name: duration, values: [1]}\n");
  EXPECT_NE(column.find("axes[1].name: the column 'duration' is already"), std::string::npos) << column;
  const std::string timing = errorOf(dir, "outputs: [fell, wall_time]\n");
  EXPECT_NE(timing.find("spec.yaml:2:17: outputs[1]"), std::string::npos) << timing;
  const std::string magnitude = errorOf(dir,
      "kind: max_impulse\npush: {link: chest, direction: [1, 0, 0], start: 1, duration: 0.1}\n"
      "axes:\n  - {key: push.magnitude, values: [1]}\n");
  EXPECT_NE(magnitude.find("axes[0].key: a max_impulse case searches the magnitude"), std::string::npos) << magnitude;
  EXPECT_NE(errorOf(dir, "kind: max_impulse\n").find("missing required key 'push'"), std::string::npos);
  EXPECT_NE(errorOf(dir, "search: {tolerance: 1}\n").find("only max_impulse cases take 'search'"), std::string::npos);
  const std::string big = errorOf(dir, "axes:\n  - {key: duration, range: {from: 0, to: 1, step: 1e-9}}\n");
  EXPECT_NE(big.find("more than 1000000 values"), std::string::npos) << big;
}

TEST(SweepSpec, AMissingScenarioIsNamedAtItsKey) {
  const TempDir dir;
  try {
    loadSweepSpec(dir.write("spec.yaml", "scenario: nowhere.yaml\n"));
    FAIL() << "loaded";
  } catch (const engine::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("spec.yaml:1:11: scenario: file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::app
