// loadScenarioTree: a tree held in memory loads as its file would, relative paths against
// the file it came from, its hash following what the tree says.
#include <gtest/gtest.h>

#include "engine/scenario/scenario_loader.hpp"
#include "engine/scenario/yaml_reader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::engine {
namespace {

using pushsim::testing::sourcePath;

TEST(ScenarioTree, AnUnchangedTreeLoadsAsItsFile) {
  const std::string path = sourcePath("scenarios/lqr_push_double_support.yaml");
  const Scenario file = loadScenario(path);
  const Scenario tree = loadScenarioTree(YamlNode::loadFile(path).raw(), path);
  EXPECT_EQ(tree.urdf_path, file.urdf_path);  // the relative robot path resolved alike
  EXPECT_EQ(tree.posture_name, "stand_centered");
  EXPECT_EQ(tree.q0, file.q0);
  ASSERT_EQ(tree.pushes.size(), 2u);
  EXPECT_EQ(tree.pushes[1].direction_W, file.pushes[1].direction_W);
  EXPECT_EQ(tree.controller.params, file.controller.params);
  // the same tree, the same hash
  EXPECT_EQ(loadScenarioTree(YamlNode::loadFile(path).raw(), path).hash, tree.hash);
}

TEST(ScenarioTree, AnOverrideChangesTheScenarioAndItsHash) {
  const std::string path = sourcePath("scenarios/lqr_push_double_support.yaml");
  YAML::Node root = YAML::Clone(YamlNode::loadFile(path).raw());
  const std::uint64_t before = loadScenarioTree(root, path).hash;
  root["pushes"][0]["force"] = 40;
  const Scenario s = loadScenarioTree(root, path);
  EXPECT_EQ(s.pushes[0].force, 40.0);
  EXPECT_NE(s.hash, before);
}

TEST(ScenarioTree, ErrorsNameTheFileAndKey) {
  const std::string path = sourcePath("scenarios/stand.yaml");
  YAML::Node root = YAML::Clone(YamlNode::loadFile(path).raw());
  root["controller"]["gain"] = 1;
  try {
    loadScenarioTree(root, path);
    FAIL() << "loaded";
  } catch (const ScenarioError& e) {
    // a key set in memory has no line of its own
    EXPECT_EQ(std::string(e.what()).rfind(path + ": controller.gain: unknown key", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::engine
