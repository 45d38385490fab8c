// Key paths into a YAML tree: parsing, setting (maps made on the way, lists never grown) and
// finding.
#include "app/sweep/key_path.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pushsim::app {
namespace {

TEST(KeyPath, ParsesKeysAndIndices) {
  const std::vector<KeyStep> p = parseKeyPath("pushes[0].direction");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(std::get<std::string>(p[0]), "pushes");
  EXPECT_EQ(std::get<std::size_t>(p[1]), 0u);
  EXPECT_EQ(std::get<std::string>(p[2]), "direction");
  EXPECT_EQ(parseKeyPath("a[2][11]").size(), 3u);
  EXPECT_EQ(std::get<std::size_t>(parseKeyPath("a[2][11]")[2]), 11u);
}

TEST(KeyPath, RefusesMalformedPaths) {
  for (const char* bad : {"", ".a", "a.", "a..b", "a[", "a[]", "a[x]", "a[-1]", "a]b", "a[0]b"}) {
    EXPECT_THROW(parseKeyPath(bad), std::invalid_argument) << bad;
  }
}

TEST(KeyPath, SetMakesMissingMapsAndReplacesValues) {
  YAML::Node root = YAML::Load("duration: 3\npushes:\n  - {force: 10, start: 1}\n");
  setKeyPath(root, parseKeyPath("controller.R"), YAML::Node("0.5"));
  setKeyPath(root, parseKeyPath("pushes[0].force"), YAML::Node("20"));
  setKeyPath(root, parseKeyPath("duration"), YAML::Load("[1, 2]"));
  EXPECT_EQ(root["controller"]["R"].Scalar(), "0.5");
  EXPECT_EQ(root["pushes"][0]["force"].Scalar(), "20");
  EXPECT_EQ(root["pushes"][0]["start"].Scalar(), "1");  // the rest of the push stays
  EXPECT_TRUE(root["duration"].IsSequence());
  // the value carries no line of its own: messages about it must not point into another file
  EXPECT_TRUE(root["controller"]["R"].Mark().is_null());
}

TEST(KeyPath, SetNeverGrowsAListNorWalksIntoAScalar) {
  YAML::Node root = YAML::Load("duration: 3\npushes:\n  - {force: 10}\n");
  EXPECT_THROW(setKeyPath(root, parseKeyPath("pushes[1].force"), YAML::Node("1")), std::invalid_argument);
  EXPECT_THROW(setKeyPath(root, parseKeyPath("duration.x"), YAML::Node("1")), std::invalid_argument);
  EXPECT_THROW(setKeyPath(root, parseKeyPath("duration[0]"), YAML::Node("1")), std::invalid_argument);
  EXPECT_EQ(root["pushes"].size(), 1u);
}

TEST(KeyPath, QuotedTextStaysText) {
  YAML::Node root = YAML::Load("a: 1\n");
  setKeyPath(root, parseKeyPath("a"), YAML::Load("\"0.3\""));
  EXPECT_EQ(root["a"].Tag(), "!");
}

TEST(KeyPath, FindDoesNotAddWhatItLooksFor) {
  const YAML::Node root = YAML::Load("walking: {steps_landed: 8}\npushes: [{impulse_norm: 4.5}]\n");
  ASSERT_TRUE(findKeyPath(root, parseKeyPath("walking.steps_landed")));
  EXPECT_EQ(findKeyPath(root, parseKeyPath("pushes[0].impulse_norm"))->Scalar(), "4.5");
  EXPECT_FALSE(findKeyPath(root, parseKeyPath("walking.nothing")));
  EXPECT_FALSE(findKeyPath(root, parseKeyPath("pushes[3]")));
  EXPECT_FALSE(root["walking"]["nothing"]);
  EXPECT_EQ(root["walking"].size(), 1u);
}

}  // namespace
}  // namespace pushsim::app
