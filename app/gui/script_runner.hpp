#pragma once
// Plays a GUI script (gui_script.hpp) frame by frame: mouse and key commands are injected
// into ImGui's input state between the GLFW backend's update and ImGui::NewFrame(), so they
// take the same path as real input; the other commands call the app through ScriptHost.
#include <imgui.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/gui_script.hpp"

namespace pushsim::app {

/// What a script can ask of the app besides input.
class ScriptHost {
 public:
  virtual ~ScriptHost() = default;
  virtual void scriptPlay(bool play) = 0;
  virtual void scriptReset() = 0;
  virtual void scriptStep(int ticks) = 0;
  virtual void scriptSpeed(double speed) = 0;
  virtual void scriptParam(const std::string& key, double value) = 0;
  virtual void scriptOverlay(const std::string& name, bool on) = 0;
  virtual void scriptCamera(const std::string& preset) = 0;
  virtual void scriptJoint(const std::string& name) = 0;
  virtual void scriptGait(const std::string& field, const std::string& value) = 0;
  virtual void scriptWalk(const std::string& action) = 0;  // start, stop, apply
  virtual void scriptOpen(const std::string& path) = 0;
  virtual void scriptSaveSession(const std::string& path) = 0;
  virtual void scriptSaveParams(const std::string& path) = 0;
  virtual void scriptScreenshot(const std::string& path) = 0;  // after the frame is drawn
  virtual void scriptQuit() = 0;
  /// No parameter change or command is still on its way to the simulation.
  virtual bool scriptIdle() const = 0;
};

class ScriptRunner {
 public:
  ScriptRunner(std::vector<ScriptCommand> commands, std::string file);

  /// Call after the platform backend's NewFrame and before ImGui::NewFrame(). `clock_stopped`:
  /// the simulation has ended (it stops a second after a fall, or at the scenario's end) and
  /// its time will not reach the commands still to come, which then run in order at once.
  /// `generation` is the session's (SimSnapshot::generation): when it changes (Reset, Open),
  /// the simulation's time starts again at 0 and the script's clock goes on from where it was,
  /// so script times count simulated time across sessions and never go backwards.
  /// @throws std::invalid_argument naming the script line on a bad argument.
  void beforeNewFrame(ImGuiIO& io, double sim_time, bool clock_stopped, ScriptHost& host,
                      std::uint64_t generation = 0);
  /// The script's clock: the simulated time of the sessions before this one plus this one's [s].
  double clock() const { return offset_ + last_sim_time_; }
  /// Call once the frame is drawn, before it is shown.
  void afterRender(ScriptHost& host);
  bool done() const { return next_ >= commands_.size() && phase_ == 0; }
  /// The session time [s] of the next `pause` still to come, if the session's time can reach it
  /// without a Reset or Open first. Handed to the physics thread, which pauses at exactly that
  /// tick: the frames that run the script take wall time, so by the time a frame sees the
  /// clock past a pause the physics may have run on (more on a loaded machine).
  struct PauseAhead {
    std::size_t line = 0;  // the script line of the `pause`
    double t = 0.0;        // its session time [s]
    bool operator==(const PauseAhead& o) const { return line == o.line && t == o.t; }
  };
  std::optional<PauseAhead> nextPause() const;
  /// The GLFW key code of a key name (A-Z, 0-9, SPACE, PERIOD, ESCAPE, UP, DOWN, LEFT, RIGHT,
  /// ENTER, TAB), or -1.
  static int keyCode(const std::string& name);

 private:
  void start(const ScriptCommand& c, ImGuiIO& io, ScriptHost& host);
  void continueInput(ImGuiIO& io);

  std::vector<ScriptCommand> commands_;
  std::string file_;
  std::size_t next_ = 0;
  // a command that spans frames: 0 none, else frames done so far
  int phase_ = 0;
  const ScriptCommand* active_ = nullptr;
  int frames_ = 0;         // drag: frames of motion; wait-frames: frames to wait
  int button_ = 0;
  bool shift_ = false;
  ImVec2 from_, to_;
  int key_ = -1;
  std::string screenshot_;
  bool owns_mouse_ = false;  // the script has used the mouse: it stays at mouse_
  ImVec2 mouse_;
  bool idle_wait_ = false;
  int idle_frames_ = 0;
  std::uint64_t generation_ = 0;
  bool seen_generation_ = false;
  double offset_ = 0.0;         // the simulated time of the sessions before this one [s]
  double last_sim_time_ = 0.0;  // this session's time at the last frame [s]
  bool new_session_pending_ = false;  // a Reset or Open has been asked, its generation not seen
};

}  // namespace pushsim::app
