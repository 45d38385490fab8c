#include "app/gui/script_runner.hpp"

#define GLFW_INCLUDE_NONE  // only the key codes are used here
#include <GLFW/glfw3.h>

#include <stdexcept>

namespace pushsim::app {

ScriptRunner::ScriptRunner(std::vector<ScriptCommand> commands, std::string file)
    : commands_(std::move(commands)), file_(std::move(file)) {
  for (const ScriptCommand& c : commands_) {
    if (c.name == "key" && keyCode(c.args[0]) < 0) {
      throw std::invalid_argument(file_ + ":" + std::to_string(c.line) + ": unknown key '" +
                                  c.args[0] + "'");
    }
  }
}

int ScriptRunner::keyCode(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name == "SPACE") return GLFW_KEY_SPACE;
  if (name == "PERIOD") return GLFW_KEY_PERIOD;
  if (name == "ESCAPE") return GLFW_KEY_ESCAPE;
  if (name == "UP") return GLFW_KEY_UP;
  if (name == "DOWN") return GLFW_KEY_DOWN;
  if (name == "LEFT") return GLFW_KEY_LEFT;
  if (name == "RIGHT") return GLFW_KEY_RIGHT;
  if (name == "ENTER") return GLFW_KEY_ENTER;
  if (name == "TAB") return GLFW_KEY_TAB;
  return -1;
}

std::optional<ScriptRunner::PauseAhead> ScriptRunner::nextPause() const {
  if (new_session_pending_) return std::nullopt;
  for (std::size_t i = next_; i < commands_.size(); ++i) {
    const std::string& n = commands_[i].name;
    if (n == "pause") return PauseAhead{static_cast<std::size_t>(commands_[i].line), commands_[i].t - offset_};
    // a new session's clock starts again at 0; `step` pauses by itself
    if (n == "reset" || n == "open" || n == "step") return std::nullopt;
  }
  return std::nullopt;
}

void ScriptRunner::beforeNewFrame(ImGuiIO& io, double sim_time, bool clock_stopped, ScriptHost& host,
                                  std::uint64_t generation) {
  // a new session (Reset, Open) restarts the simulation's time, not the script's
  if (seen_generation_ && generation != generation_) {
    offset_ += last_sim_time_;
    new_session_pending_ = false;
  }
  generation_ = generation;
  seen_generation_ = true;
  last_sim_time_ = sim_time;
  const double script_time = offset_ + sim_time;
  if (owns_mouse_) {
    // the real cursor (e.g. Xvfb's, parked mid-screen) does not move the scripted one
    io.MousePos = mouse_;
    for (bool& down : io.MouseDown) down = false;
  }
  if (phase_ > 0) {
    continueInput(io);
    return;
  }
  // commands that take no frame run back to back; the first one that does ends the frame
  while (next_ < commands_.size() && phase_ == 0) {
    const ScriptCommand& c = commands_[next_];
    if (c.t > script_time + 1e-9 && !clock_stopped) return;
    ++next_;
    try {
      start(c, io, host);
    } catch (const std::invalid_argument& e) {
      // a value the app refuses (a parameter out of its range): the script's line says which
      const std::string what = e.what();
      if (what.rfind(file_ + ":", 0) == 0) throw;
      throw std::invalid_argument(file_ + ":" + std::to_string(c.line) + ": " + c.name + ": " + what);
    }
  }
}

void ScriptRunner::start(const ScriptCommand& c, ImGuiIO& io, ScriptHost& host) {
  const std::string& n = c.name;
  auto num = [&](std::size_t i) { return scriptNumber(c, i, file_); };
  active_ = &c;
  if (n == "key") {
    key_ = keyCode(c.args[0]);
    io.KeysDown[key_] = true;
    phase_ = 1;
  } else if (n == "click" || n == "drag") {
    from_ = ImVec2(static_cast<float>(num(0)), static_cast<float>(num(1)));
    to_ = n == "click" ? from_ : ImVec2(static_cast<float>(num(2)), static_cast<float>(num(3)));
    frames_ = n == "click" ? 0 : 10;
    button_ = 0;
    shift_ = false;
    for (std::size_t i = 4; n == "drag" && i < c.args.size(); ++i) {
      const std::string& w = c.args[i];
      if (w == "left") button_ = 0;
      else if (w == "right") button_ = 1;
      else if (w == "middle") button_ = 2;
      else if (w == "shift") shift_ = true;
      else frames_ = static_cast<int>(num(i));
    }
    io.MousePos = from_;
    io.MouseDown[button_] = true;
    io.KeyShift = shift_;
    owns_mouse_ = true;
    mouse_ = from_;
    phase_ = 1;
  } else if (n == "scroll" || n == "move") {
    io.MousePos = ImVec2(static_cast<float>(num(0)), static_cast<float>(num(1)));
    if (n == "scroll") io.MouseWheel += static_cast<float>(num(2));
    owns_mouse_ = true;
    mouse_ = io.MousePos;
  } else if (n == "play" || n == "pause") {
    host.scriptPlay(n == "play");
  } else if (n == "reset") {
    new_session_pending_ = true;
    host.scriptReset();
  } else if (n == "step") {
    host.scriptStep(static_cast<int>(num(0)));
  } else if (n == "speed") {
    host.scriptSpeed(num(0));
  } else if (n == "param") {
    host.scriptParam(c.args[0], num(1));
  } else if (n == "overlay") {
    host.scriptOverlay(c.args[0], c.args[1] == "on");
  } else if (n == "camera") {
    host.scriptCamera(c.args[0]);
  } else if (n == "joint") {
    host.scriptJoint(c.args[0]);
  } else if (n == "gait") {
    host.scriptGait(c.args[0], c.args[1]);
  } else if (n == "walk") {
    host.scriptWalk(c.args[0]);
  } else if (n == "open") {
    new_session_pending_ = true;
    host.scriptOpen(c.args[0]);
  } else if (n == "save-session") {
    host.scriptSaveSession(c.args[0]);
  } else if (n == "save-params") {
    host.scriptSaveParams(c.args[0]);
  } else if (n == "screenshot") {
    screenshot_ = c.args[0];
    phase_ = 1;  // taken once this frame is drawn
  } else if (n == "wait-frames") {
    frames_ = static_cast<int>(num(0));
    phase_ = frames_ > 0 ? 1 : 0;
  } else if (n == "wait-idle") {
    idle_wait_ = true;
    idle_frames_ = 0;
    phase_ = 1;
  } else if (n == "quit") {
    host.scriptQuit();
  }
}

void ScriptRunner::continueInput(ImGuiIO& io) {
  const std::string& n = active_->name;
  if (n == "key") {
    io.KeysDown[key_] = false;
    phase_ = 0;
  } else if (n == "click" || n == "drag") {
    // frames 1..frames_ move; the frame after releases
    if (phase_ <= frames_) {
      const float s = static_cast<float>(phase_) / static_cast<float>(frames_);
      io.MousePos = ImVec2(from_.x + s * (to_.x - from_.x), from_.y + s * (to_.y - from_.y));
      mouse_ = io.MousePos;
      io.MouseDown[button_] = true;
      io.KeyShift = shift_;
      ++phase_;
    } else {
      io.MousePos = to_;
      mouse_ = to_;
      io.MouseDown[button_] = false;
      io.KeyShift = false;
      phase_ = 0;
    }
  } else if (n == "wait-frames") {
    phase_ = phase_ >= frames_ ? 0 : phase_ + 1;
  } else if (n == "screenshot") {
    // taken in afterRender
  } else if (n == "wait-idle") {
    // ended in afterRender
  } else {
    phase_ = 0;
  }
}

void ScriptRunner::afterRender(ScriptHost& host) {
  if (phase_ == 0 || active_ == nullptr) return;
  if (active_->name == "screenshot") {
    host.scriptScreenshot(screenshot_);
    phase_ = 0;
  } else if (active_->name == "wait-idle") {
    // idle over a few frames, so that snapshots with the applied change have arrived
    idle_frames_ = host.scriptIdle() ? idle_frames_ + 1 : 0;
    if (idle_frames_ >= 3) phase_ = 0;
  }
}

}  // namespace pushsim::app
