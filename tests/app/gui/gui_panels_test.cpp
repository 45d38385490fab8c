// The panels laid out by Dear ImGui without a window (headless_imgui.hpp), on snapshots of
// real sessions: nothing runs off a window's right edge, whatever the controller, its gain
// set's name or the reason of a fall; Esc closes a combo box before it cancels a push.
#include "app/gui/gui_panels.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <thread>

#include "app/gui/physics_thread.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/app/gui/headless_imgui.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::HeadlessImGui;
using pushsim::testing::sourcePath;

class NoActions final : public GuiActions {
 public:
  void setRunning(bool) override {}
  void step(int) override {}
  void reset() override {}
  void open(const std::string&) override {}
  void setSpeed(double) override {}
  void saveSession(const std::string&) override {}
  void saveParams(const std::string&) override {}
  void paramsEdited() override {}
  void actuationEdited() override {}
  void cameraPreset(engine::CameraPreset) override {}
  void viewChanged() override {}
  void setGait(const control::GaitDef&) override { ++gait_changes; }
  void stopWalking() override { ++stops; }
  TunerStatus tuner() const override { return status; }
  int gait_changes = 0;
  int stops = 0;
  TunerStatus status;
};

// the snapshot a paused session publishes after `ticks` ticks, with every plot channel
std::unique_ptr<SimSnapshot> snapshotOf(const std::string& scenario, int ticks) {
  PhysicsThreadDef def;
  def.start_running = false;
  const engine::Scenario s = engine::loadScenario(sourcePath(scenario));
  PhysicsThread physics(s, def);
  std::unique_ptr<SimSnapshot> snap;
  // the first snapshot names the session's plot channels, as in the app
  for (int i = 0; i < 20000 && !physics.takeSnapshot(snap); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!snap) {
    ADD_FAILURE() << "no first snapshot";
    return snap;
  }
  physics.setPlotChannels(plotChannelSelection(snap->plot_channels, *s.model, 0), 10.0);
  physics.step(ticks);
  for (int i = 0; i < 20000; ++i) {
    if (physics.takeSnapshot(snap) && snap->ticks == ticks && !snap->plots.t.empty()) return snap;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ADD_FAILURE() << "no snapshot after " << ticks << " ticks";
  return snap;
}

GuiState stateFor(std::unique_ptr<SimSnapshot> snap) {
  GuiState st;
  st.edit_params = snap->controller_params;
  st.edit_actuation = snap->actuation_params;
  st.show_gains = true;
  st.snapshot = std::move(snap);
  return st;
}

// draws a few frames of every panel at the app's default size; the collapsed sections open
void drawFrames(HeadlessImGui& gui, GuiState& st, GuiActions& act, int frames) {
  for (int f = 0; f < frames; ++f) {
    gui.newFrame();
    drawPanels(st, act, 1280, 720);
    gui.endFrame();
    if (f == 0) {
      if (ImGuiWindow* w = HeadlessImGui::window("pushsim")) HeadlessImGui::openHeader(w, "View");
      if (ImGuiWindow* w = HeadlessImGui::window("###controller")) {
        HeadlessImGui::openHeader(w, "Torque loop and sensing (thesis ch. 2)");
      }
    }
  }
}

void expectEverythingFits(const std::string& what, int windows = 4) {
  int checked = 0;
  for (const char* name : {"pushsim", "###controller", "Plots", "Gains", "Gait"}) {
    const ImGuiWindow* w = HeadlessImGui::window(name);
    if (w == nullptr || !w->WasActive) continue;
    ++checked;
    EXPECT_LE(HeadlessImGui::overflow(w), 0.5f)
        << what << ": something in window '" << w->Name << "' runs "
        << HeadlessImGui::overflow(w) << " px past its right edge";
  }
  EXPECT_EQ(checked, windows) << what;
}

TEST(GuiPanels, EverythingFitsItsWindowIncludingAFallsMessage) {
  HeadlessImGui gui(1280.0f, 720.0f);
  NoActions act;
  GuiState st = stateFor(snapshotOf("scenarios/wall_push.yaml", 20));
  ASSERT_TRUE(st.snapshot->gains) << "lqr_momentum has a gain matrix";
  // a balance controller: no references in the plots, no gait panel
  EXPECT_EQ(st.snapshot->plots.values.size(), 11u);
  EXPECT_FALSE(st.snapshot->walk.has_value());
  drawFrames(gui, st, act, 4);
  expectEverythingFits("wall_push, standing");
  EXPECT_EQ(HeadlessImGui::window("Gait"), nullptr);

  // a fall, with the longest reasons SimLoop gives, a long run and a rejected change
  st.snapshot->status = RunStatus::Fell;
  st.snapshot->fall_reason = "r_upper_arm touched the ground";
  st.snapshot->t = 1234.567;
  st.snapshot->ticks = 1234567;
  act.status.error = "R: must be > 0, got -1 (lqr_momentum rejects the design: the DARE has no solution)";
  act.status.last_done = 1;
  drawFrames(gui, st, act, 3);
  expectEverythingFits("wall_push, fallen");
  st.snapshot->status = RunStatus::Completed;
  st.snapshot->fall_reason = "base below 0.45 m";
  drawFrames(gui, st, act, 3);
  expectEverythingFits("wall_push, fell earlier");
  // a change being prepared, then one prepared
  act.status.error.clear();
  act.status.busy = true;
  drawFrames(gui, st, act, 3);
  expectEverythingFits("wall_push, preparing");
  act.status.busy = false;
  act.status.last_seconds = 0.0123456;
  drawFrames(gui, st, act, 3);
  expectEverythingFits("wall_push, prepared");
}

// walking_lqr: the plots get the CoM and ZMP references (by their telemetry names) and the
// gait panel shows the walk, all within the windows
TEST(GuiPanels, AWalkingControllerAddsReferencesAndTheGaitPanel) {
  HeadlessImGui gui(1280.0f, 720.0f);
  NoActions act;
  // 2.0 s: the first step (the left foot) swings, the robot stands on its right foot
  GuiState st = stateFor(snapshotOf("scenarios/walk_in_place.yaml", 2000));
  const SimSnapshot& s = *st.snapshot;
  ASSERT_TRUE(s.walk.has_value());
  EXPECT_EQ(s.walk->phase, "right_single_support");
  EXPECT_EQ(s.walk->steps_started, 1);
  EXPECT_EQ(s.walk->steps_planned, 10);
  EXPECT_TRUE(s.walk->walking);
  ASSERT_TRUE(s.gait.has_value());
  EXPECT_EQ(s.gait->steps, 10);
  ASSERT_EQ(s.plots.values.size(), 15u);
  // the references are the controller's telemetry, after the 11 other series (CoM ref x, y,
  // ZMP ref x, y): the ZMP reference rests under the stance (right) sole
  const std::vector<float>& zmp_ref_y = s.plots.values[14];
  ASSERT_FALSE(zmp_ref_y.empty());
  EXPECT_NEAR(zmp_ref_y.back(), -0.1, 0.02);
  st.edit_gait = *s.gait;
  drawFrames(gui, st, act, 4);
  expectEverythingFits("walk_in_place", 5);
  // a gait the panel shows problems for, still within the window
  st.edit_gait.pattern = control::GaitPattern::SidewaysLeft;
  st.edit_gait.steps = 3;
  st.gait_edited = true;
  drawFrames(gui, st, act, 3);
  expectEverythingFits("walk_in_place, odd sideways steps", 5);
  EXPECT_EQ(act.gait_changes, 0);
  EXPECT_EQ(act.stops, 0);
}

// planner mpc: the plots add the MPC's ZMP slack after the references; all still fits
// the slack and the controller's time per tick are sampled (the slack of wall_push_hand.yaml's
// 28 N s push, 7.4 s, reaches about 2 cm)
TEST(GuiPanels, TheMpcWalkAddsItsSlackAndControllerTimePlots) {
  HeadlessImGui gui(1280.0f, 720.0f);
  NoActions act;
  GuiState st = stateFor(snapshotOf("scenarios/wall_push_hand.yaml", 7800));
  const SimSnapshot& s = *st.snapshot;
  ASSERT_EQ(s.plots.values.size(), 17u);
  const std::vector<float>& slack = s.plots.values[15];
  ASSERT_FALSE(slack.empty());
  EXPECT_GE(*std::min_element(slack.begin(), slack.end()), 0.0f);
  EXPECT_GT(*std::max_element(slack.begin(), slack.end()), 0.005f);
  EXPECT_LT(*std::max_element(slack.begin(), slack.end()), 0.2f);
  const std::vector<float>& ms = s.plots.values[16];
  ASSERT_EQ(ms.size(), slack.size());
  EXPECT_GT(*std::max_element(ms.begin(), ms.end()), 0.0f);
  st.edit_gait = *s.gait;
  drawFrames(gui, st, act, 4);
  expectEverythingFits("wall_push_hand", 5);
}

TEST(GuiPanels, EscClosesAnOpenComboBeforeItCancelsAnAimedPush) {
  HeadlessImGui gui(640.0f, 480.0f);
  GuiState st;
  st.aim = Aim{};
  st.aim->link = "chest";
  bool open_now = false;
  auto frame = [&](bool open_combo, const std::function<void()>& before_widgets) {
    gui.newFrame();
    if (before_widgets) before_widgets();
    ImGui::Begin("w");
    if (open_combo) ImGui::OpenPopup("##combo_popup");
    if (ImGui::BeginPopup("##combo_popup")) {
      ImGui::Selectable("one");
      ImGui::EndPopup();
    }
    open_now = ImGui::IsPopupOpen("##combo_popup");
    ImGui::End();
    gui.endFrame();
  };
  frame(true, {});
  frame(false, {});
  ASSERT_TRUE(open_now);
  EscapeAction did = EscapeAction::None;
  frame(false, [&] { did = onEscape(st, false); });
  EXPECT_EQ(did, EscapeAction::ClosedPopups);
  EXPECT_FALSE(open_now);
  EXPECT_TRUE(st.aim) << "the first Esc only closed the combo";
  // with no popup open, Esc cancels the aim; while a text field has the keyboard it does not
  frame(false, [&] { did = onEscape(st, true); });
  EXPECT_EQ(did, EscapeAction::None);
  EXPECT_TRUE(st.aim);
  frame(false, [&] { did = onEscape(st, false); });
  EXPECT_EQ(did, EscapeAction::CancelledAim);
  EXPECT_FALSE(st.aim);
  frame(false, [&] { did = onEscape(st, false); });
  EXPECT_EQ(did, EscapeAction::None);
}

}  // namespace
}  // namespace pushsim::app
