#include "app/gui/gui_app.hpp"

// GL comes from the renderer's core-profile header, not from GLFW
#include "engine/render/gl_api.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/gui/gait_edit.hpp"
#include "app/gui/gui_panels.hpp"
#include "app/gui/param_panel.hpp"
#include "control/actuator/actuation_params.hpp"
#include "app/gui/physics_thread.hpp"
#include "app/gui/picking.hpp"
#include "app/gui/script_runner.hpp"
#include "app/gui/session_timeline.hpp"
#include "app/gui/window_fit.hpp"
#include "engine/render/gl_renderer.hpp"
#include "engine/render/image.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string glfw_error;  // the last GLFW error, for messages

void onGlfwError(int code, const char* text) {
  glfw_error = "GLFW error " + std::to_string(code) + ": " + text;
}

std::vector<std::string> listScenarios(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

// timings of the whole session, for --stats
struct Stats {
  std::vector<double> frame_s;   // time between frame starts [s]
  std::vector<double> ui_s;      // events, snapshot, input and panels up to ImGui::Render [s]
  std::vector<double> scene_s;   // 3D scene [s]
  std::vector<double> render_s;  // 3D scene and ImGui draw calls, to glFinish [s]
  std::vector<double> swap_s;    // glfwSwapBuffers [s]
  std::vector<double> rtf;       // measured RTF at frames where the physics ran at speed 1
  std::vector<double> load;      // physics load at those frames
};

class GuiApp final : public GuiActions, public ScriptHost {
 public:
  GuiApp(const GuiOptions& options, const engine::Scenario& scenario) : options_(options) {
    createWindow();
    renderer_ = std::make_unique<engine::GlRenderer>();
    for (const control::Geometry& g : scenario.model->visuals) {
      if (g.shape.type == control::Shape::Type::Mesh) renderer_->preloadMesh(g.shape.mesh_path);
    }
    PhysicsThreadDef def;
    def.session.log_dir = options.log_dir;
    def.start_running = !options.paused;
    def.speed = options.speed;
    st_.speed = options.speed;
    st_.overlays.text = false;  // the panels show what the text overlay would
    st_.view = viewFromPreset(scenario.camera);
    st_.push.preset_link = scenario.world.trunk_frame;
    if (!options.script.empty()) {
      script_.emplace(loadGuiScript(options.script), options.script);
      // the first pause is set before the physics starts: it may come before the first frame
      scripted_pause_ = script_->nextPause();
      if (scripted_pause_) def.pause_at = scripted_pause_->t;
    }
    physics_ = std::make_unique<PhysicsThread>(scenario, def);
    physics_->setOverlays(st_.overlays);
    // the references of a walking controller join once the first snapshot names the channels
    physics_->setPlotChannels(plotChannelSelection({}, *scenario.model, st_.torque_joint), st_.plot_window);
    st_.scenario_files = listScenarios(options.scenarios_dir);
    for (int i = 0; i < static_cast<int>(st_.scenario_files.size()); ++i) {
      if (fs::equivalent(st_.scenario_files[i], scenario.path)) st_.scenario_index = i;
    }
  }

  ~GuiApp() override {
    physics_.reset();
    renderer_.reset();
    if (fbo_ != 0) {
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(1, &color_rb_);
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  int run() {
    Clock::time_point last = Clock::now();
    const Clock::time_point begin = last;
    while (!st_.quit && !glfwWindowShouldClose(window_)) {
      const Clock::time_point start = Clock::now();
      if (frames_ > 0) {
        const double frame_s = std::chrono::duration<double>(start - last).count();
        stats_.frame_s.push_back(frame_s);
        timeline_.addFrame(std::chrono::duration<double>(last - begin).count(), frame_s,
                           st_.snapshot ? st_.snapshot->t : 0.0);
      }
      last = start;
      frame();
      ++frames_;
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      st_.frame_ms = ms;
      if (options_.max_fps > 0.0) {
        std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(1.0 / options_.max_fps)));
      }
      const double dt = std::chrono::duration<double>(Clock::now() - start).count();
      st_.fps = st_.fps == 0.0 ? 1.0 / dt : 0.95 * st_.fps + 0.05 / dt;
    }
    wall_ = std::chrono::duration<double>(Clock::now() - begin).count();
    writeStats();
    return exit_code_;
  }

  // GuiActions
  void setRunning(bool running) override {
    running ? physics_->play() : physics_->pause();
  }
  void step(int ticks) override { physics_->step(ticks); }
  void reset() override {
    st_.aim.reset();
    physics_->reset();
  }
  void open(const std::string& path) override {
    st_.aim.reset();
    physics_->open(path);
  }
  void setSpeed(double speed) override {
    st_.speed = speed;
    physics_->setSpeed(speed);
  }
  void saveSession(const std::string& path) override { physics_->saveSession(path); }
  void saveParams(const std::string& path) override { physics_->saveParameters(path); }
  void paramsEdited() override {
    st_.requested_serial = st_.next_serial++;
    physics_->requestParams(st_.edit_params, st_.requested_serial);
  }
  void actuationEdited() override {
    st_.requested_actuation_serial = st_.next_serial++;
    physics_->requestActuation(st_.edit_actuation, st_.requested_actuation_serial);
  }
  void cameraPreset(engine::CameraPreset preset) override {
    engine::CameraPresetDef def = st_.snapshot ? st_.snapshot->camera : engine::CameraPresetDef{};
    def.preset = preset;
    def.fovy_deg = st_.view.fovy_deg;
    st_.view = viewFromPreset(def);
  }
  void viewChanged() override {
    physics_->setOverlays(st_.overlays);
    if (st_.snapshot && st_.snapshot->model) {
      physics_->setPlotChannels(
          plotChannelSelection(st_.snapshot->plot_channels, *st_.snapshot->model, st_.torque_joint),
          st_.plot_window);
    }
  }
  void setGait(const control::GaitDef& gait) override {
    st_.gait_edited = false;
    physics_->setGait(gait);
  }
  void stopWalking() override { physics_->stopWalking(); }
  TunerStatus tuner() const override { return physics_->tunerStatus(); }

  // ScriptHost
  void scriptPlay(bool play) override { setRunning(play); }
  void scriptReset() override { reset(); }
  void scriptStep(int ticks) override { step(ticks); }
  void scriptSpeed(double speed) override { setSpeed(speed); }
  void scriptParam(const std::string& key, double value) override {
    const SimSnapshot& s = *st_.snapshot;
    if (control::findParam(s.actuation_specs, key) != nullptr &&
        control::findParam(s.controller_specs, key) == nullptr) {
      const control::ParamValues before = st_.edit_actuation;
      setParamEverywhere(s.actuation_specs, st_.edit_actuation, key, value);
      if (key == "loop" || key == "sensing") control::adoptChoiceDefaults(before, st_.edit_actuation, s.model->nj);
      actuationEdited();
      return;
    }
    setParamEverywhere(s.controller_specs, st_.edit_params, key, value);
    paramsEdited();
  }
  void scriptOverlay(const std::string& name, bool on) override {
    SceneOverlays& o = st_.overlays;
    bool* field = name == "robot"             ? &o.robot
                  : name == "wall"            ? &o.wall
                  : name == "candidates"      ? &o.candidates
                  : name == "push_arrows"     ? &o.push_arrows
                  : name == "contact_arrows"  ? &o.contact_arrows
                  : name == "com"             ? &o.com
                  : name == "zmp"             ? &o.zmp
                  : name == "support_polygon" ? &o.support_polygon
                  : name == "plan"            ? &o.plan
                  : name == "text"            ? &o.text
                                              : nullptr;
    if (field == nullptr) throw std::invalid_argument("unknown overlay '" + name + "'");
    *field = on;
    viewChanged();
  }
  void scriptCamera(const std::string& preset) override {
    if (preset == "side") cameraPreset(engine::CameraPreset::Side);
    else if (preset == "front") cameraPreset(engine::CameraPreset::Front);
    else if (preset == "follow") cameraPreset(engine::CameraPreset::FollowCom);
    else if (preset == "free") cameraPreset(engine::CameraPreset::Free);
    else throw std::invalid_argument("unknown camera preset '" + preset + "'");
  }
  void scriptJoint(const std::string& name) override {
    const int j = st_.snapshot->model->findJoint(name);
    if (j < 0) throw std::invalid_argument("the robot has no joint '" + name + "'");
    st_.torque_joint = j;
    viewChanged();
  }
  void scriptGait(const std::string& field, const std::string& value) override {
    setGaitField(st_.edit_gait, field, value);
    st_.gait_edited = true;
  }
  void scriptWalk(const std::string& action) override {
    const SimSnapshot& s = *st_.snapshot;
    if (!s.walk) throw std::invalid_argument("walk " + action + ": the controller does not walk");
    if (action == "stop") {
      stopWalking();
      return;
    }
    // as the panel's buttons: only a valid gait is sent (the panel shows the problems)
    const std::vector<control::DefProblem> problems = control::gaitDefProblems(st_.edit_gait);
    if (!problems.empty()) {
      throw std::invalid_argument("walk " + action + ": gait " + problems.front().field + ": " +
                                  problems.front().message);
    }
    setGait(st_.edit_gait);
  }
  void scriptOpen(const std::string& path) override { open(path); }
  void scriptSaveSession(const std::string& path) override { saveSession(path); }
  void scriptSaveParams(const std::string& path) override { saveParams(path); }
  void scriptScreenshot(const std::string& path) override { screenshot(path); }
  void scriptQuit() override { st_.quit = true; }
  bool scriptIdle() const override {
    const TunerStatus t = physics_->tunerStatus();
    const bool applied = (st_.requested_serial == 0 ||
                          st_.snapshot->applied_serial >= st_.requested_serial ||
                          (t.last_done >= st_.requested_serial && !t.error.empty())) &&
                         st_.snapshot->applied_actuation_serial >= st_.requested_actuation_serial;
    return fresh_snapshot_ && physics_->idle() && !t.busy && applied;
  }

 private:
  void createWindow() {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
      throw std::runtime_error("pushsim-gui: cannot initialise GLFW (is DISPLAY set?): " + glfw_error);
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);  // the renderer draws offscreen and copies
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    glfwWindowHint(GLFW_SAMPLES, 0);
    // the window fits the monitor's work area (the screen less its task bars), shown once
    // placed
    std::optional<ScreenRect> work_area;
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
      ScreenRect a;
      glfwGetMonitorWorkarea(monitor, &a.x, &a.y, &a.width, &a.height);
      if (a.width > 0 && a.height > 0) work_area = a;
    }
    const ScreenRect placed = fitWindow(options_.width, options_.height, work_area);
    if ((options_.width > 0 && placed.width != options_.width) ||
        (options_.height > 0 && placed.height != options_.height)) {
      std::cerr << "pushsim-gui: the window is " << placed.width << "x" << placed.height
                << " px to fit the screen's work area\n";
    }
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    window_ = glfwCreateWindow(placed.width, placed.height, "pushsim", nullptr, nullptr);
    if (window_ == nullptr) {
      glfwTerminate();
      throw std::runtime_error("pushsim-gui: cannot open a window with OpenGL 3.3 core: " + glfw_error);
    }
    if (work_area) glfwSetWindowPos(window_, placed.x, placed.y);
    glfwShowWindow(window_);
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(options_.vsync ? 1 : 0);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the same layout every start (and in tests)
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }

  void frame() {
    const Clock::time_point u0 = Clock::now();
    glfwPollEvents();
    fresh_snapshot_ = physics_->takeSnapshot(st_.snapshot);
    if (fresh_snapshot_) onSnapshot();
    for (std::string& m : physics_->takeMessages()) {
      std::cerr << "pushsim-gui: " << m << "\n";
      st_.messages.push_back(std::move(m));
      while (st_.messages.size() > 5) st_.messages.pop_front();
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (script_) {
      try {
        // a session that has ended (a fall, the scenario's end) never reaches later times
        script_->beforeNewFrame(io, st_.snapshot->t, st_.snapshot->status != RunStatus::Running, *this,
                                st_.snapshot->generation);
        const std::optional<ScriptRunner::PauseAhead> pause = script_->nextPause();
        if (pause != scripted_pause_) {
          physics_->pauseAt(pause ? pause->t : std::numeric_limits<double>::infinity());
          scripted_pause_ = pause;
        }
      } catch (const std::exception& e) {
        std::cerr << "pushsim-gui: script: " << e.what() << "\n";
        exit_code_ = 2;
        st_.quit = true;
      }
    }
    ImGui::NewFrame();
    int w = 0;
    int h = 0;
    glfwGetWindowSize(window_, &w, &h);
    window_w_ = w;
    window_h_ = h;
    int fbw = 0;
    int fbh = 0;
    glfwGetFramebufferSize(window_, &fbw, &fbh);
    if (w <= 0 || h <= 0 || fbw <= 0 || fbh <= 0) {
      ImGui::EndFrame();
      return;
    }
    const engine::Camera camera = toCamera(st_.view, st_.snapshot->p_WCom);
    handleMouse(camera, w, h);
    handleKeys();
    drawPanels(st_, *this, w, h);
    ImGui::Render();

    const Clock::time_point r0 = Clock::now();
    stats_.ui_s.push_back(std::chrono::duration<double>(r0 - u0).count());
    render3d(camera, fbw, fbh);
    // llvmpipe under GLX runs several times slower when frames are left to pipeline into the
    // swap, so each frame is finished here (and render_ms then holds the drawing itself)
    if (options_.finish_frames) glFinish();
    const Clock::time_point i0 = Clock::now();
    stats_.scene_s.push_back(std::chrono::duration<double>(i0 - r0).count());
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (options_.finish_frames) glFinish();
    stats_.render_s.push_back(std::chrono::duration<double>(Clock::now() - r0).count());
    const SimSnapshot& s = *st_.snapshot;
    if (s.running && s.speed == 1.0 && s.ticks > 1000) {
      stats_.rtf.push_back(s.real_time_factor);
      stats_.load.push_back(s.physics_load);
    }
    if (script_) script_->afterRender(*this);
    const Clock::time_point s0 = Clock::now();
    glfwSwapBuffers(window_);
    stats_.swap_s.push_back(std::chrono::duration<double>(Clock::now() - s0).count());
  }

  // a new snapshot: follow a new session, and show the parameters in force unless a change
  // made here is still on its way
  void onSnapshot() {
    const SimSnapshot& s = *st_.snapshot;
    if (s.generation != st_.generation) {
      st_.generation = s.generation;
      st_.edit_params = s.controller_params;
      st_.requested_serial = 0;
      st_.edit_actuation = s.actuation_params;
      st_.requested_actuation_serial = 0;
      st_.aim.reset();
      st_.edit_gait = s.gait.value_or(control::defaultGaitDef());
      st_.gait_edited = false;
      // another robot opened: its preset pushes go to its trunk (a link the robot has stays)
      if (s.model && s.model->findFrame(st_.push.preset_link) < 0) st_.push.preset_link = s.trunk_frame;
      const std::string stem = fs::path(s.scenario_path).stem().string();
      st_.session_path = (fs::path("out") / stem / "session.yaml").string();
      st_.params_path = (fs::path("out") / stem / "tuned.yaml").string();
      for (int i = 0; i < static_cast<int>(st_.scenario_files.size()); ++i) {
        std::error_code ec;
        if (fs::equivalent(st_.scenario_files[i], s.scenario_path, ec)) st_.scenario_index = i;
      }
      viewChanged();
      return;
    }
    const TunerStatus t = physics_->tunerStatus();
    const bool settled = st_.requested_serial == 0 || s.applied_serial >= st_.requested_serial ||
                         (t.last_done >= st_.requested_serial && !t.error.empty());
    if (!t.busy && settled) st_.edit_params = s.controller_params;
    if (st_.requested_actuation_serial == 0 || s.applied_actuation_serial >= st_.requested_actuation_serial) {
      st_.edit_actuation = s.actuation_params;
    }
    if (!st_.gait_edited && s.gait) st_.edit_gait = *s.gait;
  }

  void handleMouse(const engine::Camera& camera, int w, int h) {
    ImGuiIO& io = ImGui::GetIO();
    const SimSnapshot& s = *st_.snapshot;
    const Eigen::Vector2d mouse(io.MousePos.x, io.MousePos.y);
    const bool inside = io.MousePos.x > -1e30f && !io.WantCaptureMouse;
    std::optional<PickHit> hover;
    if (inside && !st_.aim && s.model && s.X_WB.size() == s.model->bodies.size()) {
      hover = pickBody(*s.model, s.X_WB, mouseRay(camera, w, h, mouse.x(), mouse.y()));
    }
    if (inside && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      if (hover) {
        Aim aim;
        aim.link = hover->link;
        aim.p_L = hover->p_L;
        aim.press_px = mouse;
        aim.mouse_px = mouse;
        st_.aim = aim;
      } else {
        st_.dragging_view = true;
      }
    }
    if (inside && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
                   ImGui::IsMouseClicked(ImGuiMouseButton_Middle))) {
      if (st_.aim) {
        st_.aim.reset();  // right click cancels a push being aimed
      } else {
        panning_ = true;
      }
    }
    if (inside && io.MouseWheel != 0.0f) zoomView(st_.view, io.MouseWheel);
    if (st_.dragging_view) {
      if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        orbitView(st_.view, io.MouseDelta.x, io.MouseDelta.y);
      } else {
        st_.dragging_view = false;
      }
    }
    if (panning_) {
      if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
        panView(st_.view, s.p_WCom, io.MouseDelta.x, io.MouseDelta.y, h);
      } else {
        panning_ = false;
      }
    }
    if (st_.aim) {
      Aim& aim = *st_.aim;
      aim.mouse_px = mouse;
      aim.vertical = io.KeyShift;
      aim.f_W = dragForce(camera, h, anchorW(aim), mouse - aim.press_px, aim.vertical, st_.push);
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        if (aim.f_W) {
          st_.push.force = aim.f_W->norm();
          physics_->push({aim.link, aim.p_L, *aim.f_W, st_.push.duration});
        }
        st_.aim.reset();
      }
    } else if (hover) {
      ImGui::SetTooltip("%s: press and drag away to push", hover->link.c_str());
    }
  }

  // where the aimed point is now: it moves with its body
  Eigen::Vector3d anchorW(const Aim& aim) const {
    const SimSnapshot& s = *st_.snapshot;
    const int f = s.model->findFrame(aim.link);
    if (f < 0) return Eigen::Vector3d::Zero();
    const control::Frame& frame = s.model->frames[f];
    return s.X_WB.at(frame.body) * frame.X_BF * aim.p_L;
  }

  void presetPush(PresetDirection d) {
    const std::string& link = st_.push.preset_link;
    if (!st_.snapshot->model || st_.snapshot->model->findFrame(link) < 0) return;
    physics_->push({link, st_.push.preset_point, presetDirection(d) * st_.push.force, st_.push.duration});
  }

  void handleKeys() {
    const ImGuiIO& io = ImGui::GetIO();
    // Esc closes an open combo box first, and only then cancels a push being aimed
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) onEscape(st_, io.WantCaptureKeyboard);
    if (io.WantCaptureKeyboard) return;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (pressed(GLFW_KEY_W) || pressed(GLFW_KEY_UP)) presetPush(PresetDirection::Front);
    if (pressed(GLFW_KEY_S) || pressed(GLFW_KEY_DOWN)) presetPush(PresetDirection::Back);
    if (pressed(GLFW_KEY_A) || pressed(GLFW_KEY_LEFT)) presetPush(PresetDirection::Left);
    if (pressed(GLFW_KEY_D) || pressed(GLFW_KEY_RIGHT)) presetPush(PresetDirection::Right);
    if (pressed(GLFW_KEY_SPACE)) setRunning(!st_.snapshot->running);
    if (pressed(GLFW_KEY_PERIOD)) step(1);
    if (pressed(GLFW_KEY_R)) reset();
    if (pressed(GLFW_KEY_1)) cameraPreset(engine::CameraPreset::Side);
    if (pressed(GLFW_KEY_2)) cameraPreset(engine::CameraPreset::Front);
    if (pressed(GLFW_KEY_3)) cameraPreset(engine::CameraPreset::FollowCom);
    if (pressed(GLFW_KEY_4)) cameraPreset(engine::CameraPreset::Free);
    if (pressed(GLFW_KEY_G)) st_.show_gains = !st_.show_gains;
    if (pressed(GLFW_KEY_P)) st_.show_plots = !st_.show_plots;
  }

  void render3d(const engine::Camera& camera, int fbw, int fbh) {
    engine::Scene& scene = st_.snapshot->scene;
    scene.camera = camera;
    const bool aiming = st_.aim && st_.aim->f_W;
    if (aiming) {
      scene.push_arrows.push_back(
          {anchorW(*st_.aim), *st_.aim->f_W, engine::formatForce(st_.aim->f_W->norm()) + " (aim)"});
    }
    const double scale = std::clamp(options_.render_scale, 0.1, 1.0);
    if (scale >= 1.0) {
      renderer_->renderToFramebuffer(scene, 0, fbw, fbh);
    } else {
      // a smaller image, stretched to the window
      const int sw = std::max(1, static_cast<int>(fbw * scale));
      const int sh = std::max(1, static_cast<int>(fbh * scale));
      ensureFbo(sw, sh);
      renderer_->renderToFramebuffer(scene, fbo_, sw, sh);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, sw, sh, 0, 0, fbw, fbh, GL_COLOR_BUFFER_BIT, GL_LINEAR);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fbw, fbh);
    }
    if (aiming) scene.push_arrows.pop_back();
  }

  void ensureFbo(int w, int h) {
    if (fbo_ != 0 && fbo_w_ == w && fbo_h_ == h) return;
    if (fbo_ == 0) {
      glGenFramebuffers(1, &fbo_);
      glGenRenderbuffers(1, &color_rb_);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("pushsim-gui: cannot make the reduced-resolution framebuffer");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    fbo_w_ = w;
    fbo_h_ = h;
  }

  // the window as drawn this frame, panels included
  void screenshot(const std::string& path) {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    engine::ImageRgb8 image;
    image.resize(w, h);
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * h * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    // GL rows are bottom-up
    for (int y = 0; y < h; ++y) {
      std::copy_n(rows.data() + static_cast<std::size_t>(h - 1 - y) * w * 3, static_cast<std::size_t>(w) * 3,
                  image.at(0, y));
    }
    try {
      const fs::path p(path);
      if (p.has_parent_path()) fs::create_directories(p.parent_path());
      engine::writePng(p, image);
      std::cerr << "pushsim-gui: screenshot " << path << " (" << w << "x" << h << ")\n";
    } catch (const std::exception& e) {
      std::cerr << "pushsim-gui: cannot write the screenshot: " << e.what() << "\n";
      exit_code_ = 1;
    }
  }

  void writeStats() {
    const double fps = wall_ > 0.0 ? static_cast<double>(frames_) / wall_ : 0.0;
    char text[1024];
    std::snprintf(text, sizeof(text),
                  "{\n  \"frames\": %ld,\n  \"wall_time\": %.3f,\n  \"fps_mean\": %.2f,\n"
                  "  \"frame_ms_median\": %.2f,\n  \"frame_ms_p95\": %.2f,\n"
                  "  \"ui_ms_median\": %.2f,\n  \"scene_ms_median\": %.2f,\n"
                  "  \"render_ms_median\": %.2f,\n"
                  "  \"swap_ms_median\": %.2f,\n  \"width\": %d,\n  \"height\": %d,\n"
                  "  \"render_scale\": %.3f,\n  \"rtf_median\": %.3f,\n  \"rtf_samples\": %zu,\n"
                  "  \"physics_load_median\": %.3f,\n  \"sim_time\": %.3f\n}\n",
                  frames_, wall_, fps, 1e3 * median(stats_.frame_s),
                  1e3 * percentile(stats_.frame_s, 0.95), 1e3 * median(stats_.ui_s),
                  1e3 * median(stats_.scene_s),
                  1e3 * median(stats_.render_s), 1e3 * median(stats_.swap_s),
                  window_w_, window_h_, options_.render_scale, median(stats_.rtf),
                  stats_.rtf.size(), median(stats_.load), st_.snapshot ? st_.snapshot->t : 0.0);
    // the session minute by minute: a soak's memory and frame time over the hours
    std::string json = text;
    json.erase(json.rfind('}'));
    json.erase(json.find_last_not_of(" \n") + 1);
    json += ",\n  \"timeline\": [";
    for (std::size_t i = 0; i < timeline_.samples().size(); ++i) {
      const TimelineSample& m = timeline_.samples()[i];
      char row[200];
      std::snprintf(row, sizeof(row),
                    "%s\n    {\"wall_s\": %.0f, \"frames\": %d, \"frame_ms_median\": %.2f, "
                    "\"frame_ms_p95\": %.2f, \"rss_mb\": %.1f, \"sim_time\": %.3f}",
                    i == 0 ? "" : ",", m.wall_s, m.frames, m.frame_ms_median, m.frame_ms_p95, m.rss_mb, m.sim_time);
      json += row;
    }
    json += timeline_.samples().empty() ? "]\n}\n" : "\n  ]\n}\n";
    if (!options_.stats.empty()) {
      std::ofstream out(options_.stats);
      out << json;
      if (!out) std::cerr << "pushsim-gui: cannot write " << options_.stats << "\n";
    }
  }

  GuiOptions options_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<engine::GlRenderer> renderer_;
  std::unique_ptr<PhysicsThread> physics_;
  GuiState st_;
  std::optional<ScriptRunner> script_;
  std::optional<ScriptRunner::PauseAhead> scripted_pause_;  // the one the physics thread has
  bool fresh_snapshot_ = false;
  bool panning_ = false;
  unsigned fbo_ = 0;
  unsigned color_rb_ = 0;
  int fbo_w_ = 0;
  int fbo_h_ = 0;
  long frames_ = 0;
  int window_w_ = 0;  // the window's size at the last frame [px]
  int window_h_ = 0;
  double wall_ = 0.0;
  Stats stats_;
  SessionTimeline timeline_;
  int exit_code_ = 0;
};

}  // namespace

int runGui(const GuiOptions& options) {
  engine::Scenario scenario;
  try {
    scenario = engine::loadScenario(options.scenario);
  } catch (const std::exception& e) {
    std::cerr << "pushsim-gui: " << e.what() << "\n";
    return 2;
  }
  GuiOptions o = options;
  if (o.scenarios_dir.empty()) {
    const fs::path repo = fs::path(PUSHSIM_SOURCE_DIR) / "scenarios";
    std::error_code ec;
    o.scenarios_dir = fs::is_directory(repo, ec) ? repo : fs::path(scenario.path).parent_path();
  }
  std::unique_ptr<GuiApp> app;
  try {
    app = std::make_unique<GuiApp>(o, scenario);
  } catch (const std::invalid_argument& e) {
    std::cerr << "pushsim-gui: " << e.what() << "\n";
    return 2;
  }
  return app->run();
}

}  // namespace pushsim::app
