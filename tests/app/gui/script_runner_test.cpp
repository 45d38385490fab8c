// The scripted input's clock: a command runs once the script's time reaches it, and a Reset or
// Open (a new session generation, whose simulated time starts at 0 again) does not turn the
// script's clock back, so commands after a reset still come.
#include "app/gui/script_runner.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tests/app/gui/headless_imgui.hpp"

namespace pushsim::app {
namespace {

// records the speeds and resets asked for; the rest does nothing
struct Host : ScriptHost {
  std::vector<double> speeds;
  int resets = 0;
  void scriptPlay(bool) override {}
  void scriptReset() override { ++resets; }
  void scriptStep(int) override {}
  void scriptSpeed(double s) override { speeds.push_back(s); }
  void scriptParam(const std::string&, double) override {}
  void scriptOverlay(const std::string&, bool) override {}
  void scriptCamera(const std::string&) override {}
  void scriptJoint(const std::string&) override {}
  void scriptGait(const std::string&, const std::string&) override {}
  void scriptWalk(const std::string&) override {}
  void scriptOpen(const std::string&) override {}
  void scriptSaveSession(const std::string&) override {}
  void scriptSaveParams(const std::string&) override {}
  void scriptScreenshot(const std::string&) override {}
  void scriptQuit() override {}
  bool scriptIdle() const override { return true; }
};

TEST(ScriptRunner, TheScriptsClockGoesOnAcrossAReset) {
  testing::HeadlessImGui imgui(1280, 720);
  ImGuiIO& io = ImGui::GetIO();
  ScriptRunner runner(parseGuiScript("0.2 speed 2\n0.3 reset\n0.45 speed 3\n", "s.txt"), "s.txt");
  Host host;
  runner.beforeNewFrame(io, 0.1, false, host, 1);
  EXPECT_TRUE(host.speeds.empty());
  runner.beforeNewFrame(io, 0.3, false, host, 1);
  EXPECT_EQ(host.speeds, std::vector<double>({2.0}));
  EXPECT_EQ(host.resets, 1);
  // the new session starts at 0 s: the script's clock is 0.3 s + its time
  runner.beforeNewFrame(io, 0.0, false, host, 2);
  EXPECT_DOUBLE_EQ(runner.clock(), 0.3);
  runner.beforeNewFrame(io, 0.1, false, host, 2);
  EXPECT_EQ(host.speeds.size(), 1u);
  runner.beforeNewFrame(io, 0.16, false, host, 2);
  EXPECT_EQ(host.speeds, std::vector<double>({2.0, 3.0}));
  EXPECT_TRUE(runner.done());
}

TEST(ScriptRunner, TellsTheNextPauseAheadInItsSessionsTime) {
  testing::HeadlessImGui imgui(1280, 720);
  ImGuiIO& io = ImGui::GetIO();
  ScriptRunner runner(
      parseGuiScript("0.1 speed 2\n0.15 pause\n0.15 play\n0.3 reset\n0.4 pause\n0.5 step 3\n0.6 pause\n", "s.txt"),
      "s.txt");
  Host host;
  ASSERT_TRUE(runner.nextPause());
  EXPECT_EQ(runner.nextPause()->line, 2u);
  EXPECT_DOUBLE_EQ(runner.nextPause()->t, 0.15);
  runner.beforeNewFrame(io, 0.15, false, host, 1);  // the pause and the play run
  // the next pause comes after a reset: its session time is not known until the reset is seen
  EXPECT_FALSE(runner.nextPause());
  runner.beforeNewFrame(io, 0.3, false, host, 1);  // the reset is asked
  EXPECT_FALSE(runner.nextPause());
  runner.beforeNewFrame(io, 0.0, false, host, 2);  // the new session, 0.3 s into the script
  ASSERT_TRUE(runner.nextPause());
  EXPECT_EQ(runner.nextPause()->line, 5u);
  EXPECT_NEAR(runner.nextPause()->t, 0.1, 1e-12);
  runner.beforeNewFrame(io, 0.1, false, host, 2);
  // a step pauses by itself: nothing is looked for beyond it
  EXPECT_FALSE(runner.nextPause());
}

}  // namespace
}  // namespace pushsim::app
