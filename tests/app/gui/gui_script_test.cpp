#include "app/gui/gui_script.hpp"

#include <gtest/gtest.h>

namespace pushsim::app {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseGuiScript(text, "s.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(GuiScript, ParsesTimedCommands) {
  const std::vector<ScriptCommand> c = parseGuiScript(
      "# a session\n0.5 key W\n\n0.5 drag 640 300 540 320 12 shift  # aim up\n"
      "1 param kd 12.5\n1.2 screenshot out/a.png\n2 quit\n",
      "s.txt");
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].name, "key");
  EXPECT_EQ(c[0].args, std::vector<std::string>{"W"});
  EXPECT_EQ(c[1].line, 4);
  EXPECT_EQ(c[1].args.size(), 6u);
  EXPECT_DOUBLE_EQ(scriptNumber(c[2], 1, "s.txt"), 12.5);
  EXPECT_DOUBLE_EQ(c[3].t, 1.2);
  EXPECT_EQ(c[4].name, "quit");
}

TEST(GuiScript, ErrorsNameTheLine) {
  EXPECT_NE(errorOf("0 key W\nx key W\n").find("s.txt:2"), std::string::npos);
  EXPECT_NE(errorOf("1 key W\n0.5 quit\n").find("backwards"), std::string::npos);
  EXPECT_NE(errorOf("0 jump\n").find("unknown command 'jump'"), std::string::npos);
  EXPECT_NE(errorOf("0 click 10\n").find("takes 2 arguments"), std::string::npos);
  EXPECT_NE(errorOf("0 click 10 y\n").find("must be a number"), std::string::npos);
  EXPECT_NE(errorOf("0 drag 1 2 3 4 0\n").find("FRAMES"), std::string::npos);
  EXPECT_NE(errorOf("0 overlay com maybe\n").find("on or off"), std::string::npos);
  EXPECT_NE(errorOf("0\n").find("expected a command"), std::string::npos);
}

}  // namespace
}  // namespace pushsim::app
