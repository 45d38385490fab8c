#include "app/gui/gait_edit.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "app/gui/gui_script.hpp"

namespace pushsim::app {
namespace {

using control::GaitPattern;

TEST(GaitEdit, FieldsByTheirScenarioKeys) {
  control::GaitDef g = control::defaultGaitDef();
  setGaitField(g, "pattern", "forward");
  EXPECT_EQ(g.pattern, GaitPattern::Forward);
  g.distance = 1.0;
  setGaitField(g, "steps", "6");
  EXPECT_EQ(g.steps, 6);
  EXPECT_FALSE(g.distance.has_value()) << "a count replaces a distance";
  setGaitField(g, "single_support", "0.8");
  setGaitField(g, "double_support", "0");
  setGaitField(g, "step_length", "0.15");
  setGaitField(g, "step_width", "0.22");
  EXPECT_EQ(g.single_support, 0.8);
  EXPECT_EQ(g.double_support, 0.0);
  EXPECT_EQ(g.step_length, 0.15);
  ASSERT_TRUE(g.step_width.has_value());
  EXPECT_EQ(*g.step_width, 0.22);
  EXPECT_TRUE(control::gaitDefProblems(g).empty());
  setGaitField(g, "step_width", "auto");
  EXPECT_FALSE(g.step_width.has_value());
  // in place takes no width; the width set for the forward walk goes
  setGaitField(g, "step_width", "0.22");
  setGaitField(g, "pattern", "in_place");
  EXPECT_FALSE(g.step_width.has_value());
  EXPECT_TRUE(control::gaitDefProblems(g).empty());
  // lift false (weight shifts, the feet down) is for in place only: another pattern drops it
  g.lift = false;
  setGaitField(g, "pattern", "forward");
  EXPECT_TRUE(g.lift);
  // an odd count for a walk in pairs is a problem of the def, not of the edit
  setGaitField(g, "pattern", "turn_left");
  setGaitField(g, "steps", "3");
  ASSERT_FALSE(control::gaitDefProblems(g).empty());
  EXPECT_EQ(control::gaitDefProblems(g).front().field, "steps");
}

TEST(GaitEdit, BadFieldsAndValuesAreNamed) {
  control::GaitDef g = control::defaultGaitDef();
  auto error = [&](const std::string& field, const std::string& value) {
    try {
      setGaitField(g, field, value);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("pattern", "moonwalk").find("unknown pattern 'moonwalk'"), std::string::npos);
  EXPECT_NE(error("pattern", "list").find("scenario file"), std::string::npos);
  EXPECT_NE(error("steps", "2.5").find("whole number"), std::string::npos);
  EXPECT_NE(error("single_support", "fast").find("expected a number"), std::string::npos);
  EXPECT_NE(error("speed", "1").find("no field 'speed'"), std::string::npos);
  EXPECT_EQ(g.pattern, GaitPattern::InPlace) << "nothing changed";
}

TEST(GaitEdit, TheScriptTakesGaitAndWalkCommands) {
  const std::vector<ScriptCommand> c =
      parseGuiScript("1 gait single_support 0.8\n1 walk apply\n2 walk stop\n", "s.txt");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].args, (std::vector<std::string>{"single_support", "0.8"}));
  EXPECT_EQ(c[1].args[0], "apply");
  try {
    parseGuiScript("1 walk faster\n", "s.txt");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:1: walk: expected start, stop or apply"), std::string::npos);
  }
}

}  // namespace
}  // namespace pushsim::app
