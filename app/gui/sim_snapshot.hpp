#pragma once
// What the render thread gets from the physics thread each frame: plain copies, so that
// ImGui code never touches the SimLoop while it ticks.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/decision_status.hpp"
#include "app/gui/gain_matrix.hpp"
#include "app/gui/plot_history.hpp"
#include "app/runner/scene_builder.hpp"
#include "app/runner/sim_loop.hpp"
#include "control/controller/param_spec.hpp"
#include "control/walking/gait_def.hpp"
#include "engine/render/scene.hpp"

namespace pushsim::app {

struct SimSnapshot {
  // the session
  std::uint64_t generation = 0;   // changes on reset and open
  std::string scenario_name;
  std::string scenario_path;
  double scenario_duration = 0.0;  // the scenario's own duration [s]
  engine::CameraPresetDef camera;  // the scenario's camera
  std::shared_ptr<const control::Model> model;  // immutable, safe to read anywhere
  std::string trunk_frame;                       // the robot's trunk (robot.yaml `trunk`)
  double dt = 1e-3;                              // control period [s]
  std::string controller_type;
  std::vector<control::ParamSpec> controller_specs;
  control::ParamValues controller_params;  // in force
  std::uint64_t applied_serial = 0;        // last GUI parameter change applied
  std::vector<control::ParamSpec> actuation_specs;  // torque loop and sensing
  control::ParamValues actuation_params;            // in force
  std::uint64_t applied_actuation_serial = 0;
  int pushes_recorded = 0;                 // pushes in the session (scenario's and live)
  int events_recorded = 0;                 // parameter changes in the session

  // the run
  double t = 0.0;        // simulated time [s]
  long ticks = 0;
  RunStatus status = RunStatus::Running;
  std::string fall_reason;  // empty unless it fell
  std::string controller_state;
  bool running = false;  // playing (not paused)
  double speed = 1.0;    // requested simulated seconds per wall second; <= 0: as fast as possible
  double real_time_factor = 0.0;  // measured over the last second
  double physics_load = 0.0;      // share of the physics thread's wall time spent ticking

  // a walking controller's walk (control/walking/walking_plan_view.hpp), none for the
  // balance controllers; and the gait in force (the scenario's, or the last one set)
  struct WalkStatus {
    std::string phase;       // "left_single_support", ...
    int current_step = -1;   // the step swinging or next to lift off
    int steps_started = 0;   // lifted off, of the plan in use
    int steps_landed = 0;    // touchdowns since the start
    int steps_planned = 0;   // of the plan in use
    bool walking = false;    // between the first shift and the last step's double support
    double plan_delay = 0.0; // the plan's clock behind the simulation's [s]
    int replans = 0;
  };
  std::optional<WalkStatus> walk;
  // what a controller with the footstep MPC has just decided (slack, step timing, hand)
  std::optional<DecisionStatus> decisions;
  std::optional<control::GaitDef> gait;

  // drawing and picking
  engine::Scene scene;                      // built with the requested overlays
  std::vector<Eigen::Isometry3d> X_WB;      // pose of every body [m]
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();  // [m]

  // internals
  std::vector<std::string> plot_channels;  // every channel of the session's plot history
  PlotSeries plots;    // the channels requested, see PhysicsThread::setPlotChannels
  std::shared_ptr<const GainMatrix> gains;  // nullptr if the controller has none
};

}  // namespace pushsim::app
