#pragma once
// Everything the render thread of pushsim-gui keeps between frames. Only the main thread
// touches it; the simulation is reached through PhysicsThread commands and snapshots.
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/heatmap_widget.hpp"
#include "app/gui/push_gesture.hpp"
#include "app/gui/sim_snapshot.hpp"
#include "app/gui/view_camera.hpp"
#include "app/runner/scene_builder.hpp"

namespace pushsim::app {

/// A push being aimed with the mouse.
struct Aim {
  std::string link;                               // the body pressed on
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  // the point pressed, in the link frame [m]
  Eigen::Vector2d press_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d mouse_px = Eigen::Vector2d::Zero();
  bool vertical = false;                          // Shift held: aim in the view plane
  std::optional<Eigen::Vector3d> f_W;             // the force it would push with now [N]
};

struct GuiState {
  std::unique_ptr<SimSnapshot> snapshot;  // the newest one taken
  std::uint64_t generation = 0;           // of the snapshot's session, to notice resets

  // view
  ViewCamera view;
  SceneOverlays overlays;
  bool dragging_view = false;
  // pushing
  PushSettings push;
  std::optional<Aim> aim;
  // tuning: the values shown and edited; they follow the snapshot unless a change is pending
  control::ParamValues edit_params;
  std::uint64_t next_serial = 1;
  std::uint64_t requested_serial = 0;
  control::ParamValues edit_actuation;  // torque loop and sensing, the same way
  std::uint64_t requested_actuation_serial = 0;
  // walking: the gait being edited in the gait panel; it follows the snapshot's until edited
  control::GaitDef edit_gait;
  bool gait_edited = false;
  // plots
  int torque_joint = 0;
  float plot_window = 10.0f;  // [s]
  HeatmapStyle heatmap;
  bool show_gains = false;  // the large gains window; the controller window has a small one
  bool show_plots = true;
  // files
  std::vector<std::string> scenario_files;  // scenarios/*.yaml
  int scenario_index = -1;
  std::string session_path;    // "Save session" target
  std::string params_path;     // "Save parameters" target
  std::deque<std::string> messages;  // newest last
  // speed
  double speed = 1.0;
  double fps = 0.0;            // frames per second, smoothed
  double frame_ms = 0.0;       // last frame's time on the main thread [ms]
  bool quit = false;
};

}  // namespace pushsim::app
