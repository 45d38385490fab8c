// pushsim-gui as a person would use it, under Xvfb: a scripted session drags a push onto the
// robot, presses a preset key, changes the LQR torque cost, saves the session and takes screenshots
// through the app. The screenshots are checked by colour regions (robot, panels, plots, the
// push arrow), and the saved session is replayed headless to the same log bytes.
//
// With PUSHSIM_UPDATE_SCREENSHOTS=1 the README's screenshots/gui.png is replaced by the
// walking session's screenshot.
#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/gui/view_camera.hpp"
#include "app/runner/headless_run.hpp"
#include "control/walking/walking_plan_view.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::readFile;
using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;
namespace fs = std::filesystem;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

std::string findInPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return "";
}

struct Image {
  int w = 0;
  int h = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * w + x) * 3; }
};

Image loadPng(const fs::path& path) {
  Image img;
  int channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &img.w, &img.h, &channels, 3);
  if (data == nullptr) {
    ADD_FAILURE() << "cannot read " << path;
    return img;
  }
  img.rgb.assign(data, data + static_cast<std::size_t>(img.w) * img.h * 3);
  stbi_image_free(data);
  return img;
}

struct Box {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1), clipped to the image
};

// pixels in `box` for which `test(r, g, b)` holds
int count(const Image& img, Box b, const std::function<bool(int, int, int)>& test) {
  int n = 0;
  for (int y = std::max(0, b.y0); y < std::min(img.h, b.y1); ++y) {
    for (int x = std::max(0, b.x0); x < std::min(img.w, b.x1); ++x) {
      const unsigned char* p = img.at(x, y);
      n += test(p[0], p[1], p[2]);
    }
  }
  return n;
}

int area(Box b) { return (b.x1 - b.x0) * (b.y1 - b.y0); }

// "line L: <a's line> vs <b's line>" for the first line where two texts differ
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a);
  std::istringstream sb(b);
  std::string la;
  std::string lb;
  for (int line = 1;; ++line) {
    const bool ra = static_cast<bool>(std::getline(sa, la));
    const bool rb = static_cast<bool>(std::getline(sb, lb));
    if (!ra && !rb) return "nowhere";
    if (ra != rb || la != lb) {
      return "line " + std::to_string(line) + ":\n  " + (ra ? la.substr(0, 300) : "<end>") + "\nvs\n  " +
             (rb ? lb.substr(0, 300) : "<end>");
    }
  }
}

bool dark(int r, int g, int b) { return std::max({r, g, b}) < 70; }
bool text(int r, int g, int b) { return std::min({r, g, b}) > 200; }
// the push arrow's red, lit and shaded: (230, 31, 26) in full light, about (115, 17, 15) aside
bool redArrow(int r, int g, int b) { return r > 90 && r > 3 * g && r > 3 * b; }
bool yellowLine(int r, int g, int b) { return r > 200 && g > 150 && b < 100; }

// where the robot is on screen at the start, from the scenario's camera
struct Layout {
  Eigen::Vector2d chest;
  Box robot;
};

Layout robotLayout(const engine::Scenario& s) {
  const SimLoop loop(s);
  const control::Model& model = loop.model();
  const engine::Camera cam = toCamera(viewFromPreset(s.camera), loop.record().p_WCom);
  Layout out;
  out.robot = {kWidth, kHeight, 0, 0};
  for (const control::Geometry& g : model.collisions) {
    const Eigen::Isometry3d X_WG = loop.world().bodyPose(g.body) * g.X_BG;
    const auto px = engine::projectToPixel(cam, kWidth, kHeight, X_WG.translation());
    if (!px) continue;
    out.robot.x0 = std::min(out.robot.x0, static_cast<int>(px->x()) - 25);
    out.robot.y0 = std::min(out.robot.y0, static_cast<int>(px->y()) - 25);
    out.robot.x1 = std::max(out.robot.x1, static_cast<int>(px->x()) + 25);
    out.robot.y1 = std::max(out.robot.y1, static_cast<int>(px->y()) + 25);
    if (g.link == "chest") out.chest = *px;
  }
  return out;
}

TEST(GuiSmoke, AScriptedSessionDrawsTheRobotAndPanelsAndReplaysExactly) {
  const std::string xvfb = findInPath("xvfb-run");
  if (xvfb.empty()) {
    GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb): the GUI smoke test needs it";
  }
  const TempDir dir;
  const std::string scenario_path = sourcePath("scenarios/wall_push.yaml");
  const engine::Scenario scenario = engine::loadScenario(scenario_path);
  const Layout layout = robotLayout(scenario);
  ASSERT_GT(area(layout.robot), 100 * 200) << "the robot should fill part of the view";
  const fs::path d = dir.path();
  const int cx = static_cast<int>(layout.chest.x());
  const int cy = static_cast<int>(layout.chest.y());
  // a neutral place for the mouse: on the ground below the robot, between the panels
  const std::string park = std::to_string(cx) + " " + std::to_string(kHeight - 15);
  std::ostringstream script;
  // Paused from 0.176 s until the push is aimed and released: the physics thread pauses at
  // exactly that tick, however late the frames are on a loaded machine, so the push starts at
  // the paused time. 0.176 s is a tick where 0.175 + 0.001 is an ulp past 0.176: a replay once
  // let such a push act on a sliver of the tick before it (PhysicsWorld::timeAfterStep).
  script << "0.1 move " << park << "\n"
         << "0.176 pause\n"
         << "0.176 wait-idle\n"
         << "0.176 screenshot " << (d / "start.png").string() << "\n"
         << "0.176 overlay robot off\n"
         << "0.176 wait-idle\n"
         << "0.176 screenshot " << (d / "no_robot.png").string() << "\n"
         << "0.176 overlay robot on\n"
         // press on the chest and pull 110 px to the right and a little down: a push of about
         // 8 N s to the left and away from the camera, which lqr_momentum recovers; released
         // after 12 frames
         << "0.176 drag " << cx << " " << cy << " " << cx + 110 << " " << cy + 15 << " 12\n"
         << "0.176 move " << park << "\n"
         << "0.176 joint l_knee\n"
         << "0.176 wait-idle\n"
         << "0.176 play\n"
         << "1.3 speed 0.05\n"
         << "1.35 key S\n"  // the preset push backwards, at the dragged push's magnitude
         << "1.37 screenshot " << (d / "gui.png").string() << "\n"
         << "1.45 speed 1\n"
         << "1.6 param R 130\n"  // lqr_momentum's torque cost: new gains, designed live
         << "1.6 wait-idle\n"
         << "2.0 pause\n"
         << "2.0 save-session " << (d / "saved" / "session.yaml").string() << "\n"
         << "2.0 wait-idle\n"
         << "2.0 quit\n";
  const std::string script_path = dir.write("script.txt", script.str());
  const std::string command = xvfb + " -a -s \"-screen 0 " + std::to_string(kWidth) + "x" +
                              std::to_string(kHeight) + "x24\" " + PUSHSIM_GUI_BINARY + " " +
                              scenario_path + " --width " + std::to_string(kWidth) + " --height " +
                              std::to_string(kHeight) + " --script " + script_path + " --log " +
                              (d / "log").string() + " --stats " + (d / "stats.json").string() +
                              " > " + (d / "gui.log").string() + " 2>&1";
  const int rc = std::system(command.c_str());
  ASSERT_EQ(rc, 0) << command << "\n" << readFile((d / "gui.log").string());
  for (const char* f : {"start.png", "no_robot.png", "gui.png", "log/log.csv", "saved/session.yaml"}) {
    ASSERT_TRUE(fs::is_regular_file(d / f)) << f << "\n" << readFile((d / "gui.log").string());
  }

  const Image start = loadPng(d / "start.png");
  const Image no_robot = loadPng(d / "no_robot.png");
  const Image gui = loadPng(d / "gui.png");
  ASSERT_EQ(start.w, kWidth);
  ASSERT_EQ(start.h, kHeight);

  // the robot: its region changes when the robot overlay is off, and its light shell shows
  const Box robot = layout.robot;
  int changed = 0;
  for (int y = robot.y0; y < robot.y1; ++y) {
    for (int x = robot.x0; x < robot.x1; ++x) {
      const unsigned char* a = start.at(x, y);
      const unsigned char* b = no_robot.at(x, y);
      changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 60;
    }
  }
  EXPECT_GT(changed, area(robot) / 8) << "robot box " << robot.x0 << "," << robot.y0 << " - "
                                      << robot.x1 << "," << robot.y1;
  const auto shell = [](int r, int g, int b) {
    return std::min({r, g, b}) > 175 && std::max({r, g, b}) - std::min({r, g, b}) < 25;
  };
  EXPECT_GT(count(start, robot, shell), 3 * count(no_robot, robot, shell) + 500);

  // the panels: dark ImGui windows with text on the left and right, the scene between them
  const Box left{12, 40, 340, 330};
  const Box right{860, 40, 1268, 700};
  const Box between{400, 20, 820, 120};
  for (const Image* img : {&start, &gui}) {
    EXPECT_GT(count(*img, left, dark), area(left) * 6 / 10);
    EXPECT_GT(count(*img, right, dark), area(right) * 6 / 10);
    EXPECT_GT(count(*img, left, text), 300);
    EXPECT_LT(count(*img, between, dark), area(between) / 10);
  }
  // the plots have traces: the CoM in yellow
  EXPECT_GT(count(gui, right, yellowLine), 100);

  // the preset push acts in the last screenshot: its red arrow, absent at the start
  const Box view{350, 0, 850, kHeight};
  EXPECT_GT(count(gui, view, redArrow), count(start, view, redArrow) + 400);
  // and the dragged push came before it, at the paused time
  EXPECT_LT(engine::loadScenario((d / "saved" / "session.yaml").string()).pushes.at(1).start, 0.45);

  // the saved session: the scenario's push, the dragged one and the key's, the change of R
  const engine::Scenario saved = engine::loadScenario((d / "saved" / "session.yaml").string());
  ASSERT_EQ(saved.pushes.size(), 3u);
  EXPECT_EQ(saved.pushes[1].name, "gui1");
  EXPECT_GT(saved.pushes[1].force, 50.0);
  EXPECT_NEAR(saved.pushes[2].direction_W.x(), -1.0, 1e-12);  // S: backwards
  EXPECT_NEAR(saved.pushes[2].force, saved.pushes[1].force, 1e-9);  // at the last magnitude
  ASSERT_EQ(saved.events.size(), 1u);
  EXPECT_DOUBLE_EQ(saved.events[0].params.at("R")[0], 130.0);
  EXPECT_GE(saved.duration, 2.0);

  // `pushsim run` on the saved session gives the session's log byte for byte
  SimLoop replay(saved);
  RunOptions options;
  options.out_dir = d / "replay";
  const RunResult replayed = runHeadless(replay, options);
  EXPECT_FALSE(replayed.fell) << "lqr_momentum should recover the session's pushes";
  const std::string session_log = readFile((d / "log" / "log.csv").string());
  EXPECT_GT(session_log.size(), 100000u);
  const std::string replay_log = readFile((d / "replay" / "log.csv").string());
  EXPECT_TRUE(session_log == replay_log)
      << "the replayed log differs from the session's, first at " << firstDifference(session_log, replay_log)
      << "\n" << readFile((d / "saved" / "session.yaml").string());

  std::cout << readFile((d / "stats.json").string());
}

// walking_lqr in the app: the gait panel's single support shortened mid-walk by the script
// (as the panel's fields and Apply do), the plots with the CoM and ZMP references, the saved
// session replaying the walk and its gait change to the same log bytes
// a session that has ended never reaches later script times (the simulation stops a second
// after a fall): the rest of the script runs at once (it hung for ever before, and --stats was
// never written)
TEST(GuiSmoke, AScriptGoesOnAfterTheSessionHasEnded) {
  const std::string xvfb = findInPath("xvfb-run");
  if (xvfb.empty()) {
    GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb): the GUI smoke test needs it";
  }
  const TempDir dir;
  const fs::path d = dir.path();
  const std::string scenario_path = dir.write(
      "short.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                        "\n  posture: stand\nduration: 20.0\npushes:\n  - {link: chest, direction: [1.0, 0.0, 0.0], start: 0.1, "
                        "force: 2000, duration: 0.1}\ncontroller:\n  type: lqr_momentum\n");
  const std::string script_path =
      dir.write("script.txt", "5.0 screenshot " + (d / "after.png").string() + "\n5.0 quit\n");
  const std::string command = "timeout 120 " + xvfb + " -a -s \"-screen 0 " + std::to_string(kWidth) + "x" +
                              std::to_string(kHeight) + "x24\" " + PUSHSIM_GUI_BINARY + " " + scenario_path +
                              " --width " + std::to_string(kWidth) + " --height " + std::to_string(kHeight) +
                              " --script " + script_path + " --stats " + (d / "stats.json").string() + " > " +
                              (d / "gui.log").string() + " 2>&1";
  const int rc = std::system(command.c_str());
  ASSERT_EQ(rc, 0) << command << "\n" << readFile((d / "gui.log").string());
  EXPECT_TRUE(fs::is_regular_file(d / "after.png"));
  EXPECT_TRUE(fs::is_regular_file(d / "stats.json"));
}

TEST(GuiSmoke, AWalkChangesItsGaitLiveAndReplaysExactly) {
  const std::string xvfb = findInPath("xvfb-run");
  if (xvfb.empty()) {
    GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb): the GUI smoke test needs it";
  }
  const TempDir dir;
  const fs::path d = dir.path();
  const std::string scenario_path = sourcePath("scenarios/walk_in_place.yaml");
  std::ostringstream script;
  // step 0 (left) swings over [1.5, 2.5) s: the change at 2.0 s keeps it and step 1 (lifting
  // off at 2.6 s, inside the preview's 1.6 s) and shortens the swings from step 2 on (3.7 s);
  // the screenshot at 5.9 s is half-way through the swing of step 4 (the left foot)
  script << "0.1 move 640 705\n"
         << "1.9 gait single_support 0.8\n"
         << "1.9 gait steps 8\n"
         << "2.0 walk apply\n"
         << "2.0 wait-idle\n"
         << "5.9 pause\n"
         << "5.9 wait-idle\n"
         << "5.9 screenshot " << (d / "walk.png").string() << "\n"
         << "5.9 save-session " << (d / "saved" / "session.yaml").string() << "\n"
         << "5.9 wait-idle\n"
         << "5.9 quit\n";
  const std::string script_path = dir.write("script.txt", script.str());
  const std::string command = xvfb + " -a -s \"-screen 0 " + std::to_string(kWidth) + "x" +
                              std::to_string(kHeight) + "x24\" " + PUSHSIM_GUI_BINARY + " " +
                              scenario_path + " --width " + std::to_string(kWidth) + " --height " +
                              std::to_string(kHeight) + " --script " + script_path + " --log " +
                              (d / "log").string() + " > " + (d / "gui.log").string() + " 2>&1";
  const int rc = std::system(command.c_str());
  ASSERT_EQ(rc, 0) << command << "\n" << readFile((d / "gui.log").string());
  for (const char* f : {"walk.png", "log/log.csv", "saved/session.yaml"}) {
    ASSERT_TRUE(fs::is_regular_file(d / f)) << f << "\n" << readFile((d / "gui.log").string());
  }
  const std::string gui_log = readFile((d / "gui.log").string());
  EXPECT_EQ(gui_log.find("refused"), std::string::npos) << gui_log;

  // the panels on both sides (left: the simulation, gait and controller windows), the CoM
  // trace and its reference in the plots
  const Image walk = loadPng(d / "walk.png");
  ASSERT_EQ(walk.w, kWidth);
  ASSERT_EQ(walk.h, kHeight);
  const Box left{12, 40, 340, 280};
  const Box gait{12, 320, 340, 500};
  const Box right{860, 40, 1268, 700};
  // (the simulation window's top is dense with buttons and fields: half of it dark)
  EXPECT_GT(count(walk, left, dark), area(left) * 5 / 10);
  EXPECT_GT(count(walk, gait, dark), area(gait) * 6 / 10);
  EXPECT_GT(count(walk, gait, text), 300);
  EXPECT_GT(count(walk, right, dark), area(right) * 6 / 10);
  EXPECT_GT(count(walk, right, yellowLine), 100);
  const auto paleYellow = [](int r, int g, int b) { return r > 220 && g > 210 && b > 120 && b < 200; };
  EXPECT_GT(count(walk, right, paleYellow), 50) << "the CoM reference";

  // the saved session: the gait change at 2.0 s, replayed headless to the same bytes
  const engine::Scenario saved = engine::loadScenario((d / "saved" / "session.yaml").string());
  ASSERT_EQ(saved.events.size(), 1u);
  ASSERT_TRUE(saved.events[0].gait.has_value());
  EXPECT_EQ(saved.events[0].gait->single_support, 0.8);
  EXPECT_EQ(saved.events[0].gait->steps, 8);
  EXPECT_NEAR(saved.events[0].t, 2.0, 0.2);
  SimLoop replay(saved);
  RunOptions options;
  options.out_dir = d / "replay";
  const RunResult replayed = runHeadless(replay, options);
  EXPECT_FALSE(replayed.fell) << "the walk on the shorter timing should not fall";
  const control::WalkingPlanView* plan = replay.controller().walkingPlan();
  ASSERT_NE(plan, nullptr);
  EXPECT_GE(plan->steps_landed, 3);
  const std::string session_log = readFile((d / "log" / "log.csv").string());
  const std::string replay_log = readFile((d / "replay" / "log.csv").string());
  EXPECT_GT(session_log.size(), 100000u);
  EXPECT_TRUE(session_log == replay_log)
      << "the replayed log differs from the session's, first at " << firstDifference(session_log, replay_log);

  if (const char* update = std::getenv("PUSHSIM_UPDATE_SCREENSHOTS"); update && std::string(update) == "1") {
    fs::copy_file(d / "walk.png", sourcePath("screenshots/gui.png"), fs::copy_options::overwrite_existing);
  }
}

}  // namespace
}  // namespace pushsim::app
