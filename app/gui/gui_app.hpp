#pragma once
// pushsim-gui: a GLFW window with the scene drawn by the same GlRenderer as the headless
// videos, Dear ImGui panels on top, and the physics on its own thread (physics_thread.hpp).
#include <filesystem>
#include <string>

namespace pushsim::app {

struct GuiOptions {
  std::string scenario;                 // YAML file to open
  std::string script;                   // --script: scripted input (gui_script.hpp); empty: none
  std::filesystem::path log_dir;        // --log: the session's log.csv goes here; empty: none
  std::filesystem::path scenarios_dir;  // where "Open" lists scenarios; empty: the repo's
  std::filesystem::path stats;          // --stats: frame and physics timings as JSON at exit
  int width = 0;                        // window size [px]; 0: 1280 x 720, or less to fit
  int height = 0;                       // the monitor's work area (window_fit.hpp)
  double speed = 1.0;                   // simulated seconds per wall second (0: max)
  bool paused = false;                  // start paused
  double max_fps = 60.0;                // frame rate cap [1/s]; 0: uncapped
  double render_scale = 1.0;            // the 3D view renders at this fraction of the window
  bool vsync = false;
  bool finish_frames = true;            // glFinish before the swap (llvmpipe is faster so)
};

/// Runs the app until its window closes (or the script quits).
/// @returns the process exit code: 0, or 2 for bad input (the message is printed).
/// @throws std::runtime_error when no window or GL context can be made.
int runGui(const GuiOptions& options);

}  // namespace pushsim::app
