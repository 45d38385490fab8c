#pragma once
// A scenario: everything one experiment needs, as validated plain data (scenarios/*.yaml).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"
#include "control/controller/param_spec.hpp"
#include "control/controller/reference_motion.hpp"
#include "control/model/model.hpp"
#include "control/walking/footstep_plan.hpp"
#include "control/walking/gait_def.hpp"
#include "control/walking/gait_timeline.hpp"
#include "engine/render/camera.hpp"
#include "engine/world/fault.hpp"
#include "engine/world/push.hpp"
#include "engine/world/world_def.hpp"

namespace pushsim::engine {

struct ControllerDef {
  std::string type = "pd_posture";
  control::ParamValues params;  // complete: defaults filled in, validated
};

/// The path from desired to applied torque, and what the controller senses (thesis ch. 2).
struct ActuationDef {
  control::ParamValues params;         // complete, see control/actuator/actuation_params.hpp
  control::TorqueLoopDef torque_loop;  // from params, for the model's effort limits
  control::JointSensingDef joint_sensing = control::idealJointSensingDef();  // from params
  std::uint64_t seed = 1;              // sensing noise seed, from the scenario seed
};

/// A change during the run (recorded by the GUI, replayed by the CLI). It takes effect at the
/// first tick that starts at or after t. Empty maps change nothing. A walking controller's
/// gait change replans the walk in progress (control/walking/footstep_replan.hpp): the new
/// gait from the steps that have lifted off on, or a stop.
struct ControllerEvent {
  double t = 0.0;                  // [s]
  control::ParamValues params;     // controller: complete and validated, or empty
  control::ParamValues actuation;  // actuation: complete and validated, or empty
  std::optional<control::GaitDef> gait;  // walk on with this gait; validated
  bool stop_walking = false;       // stop the walk: the started steps and a closing step
};

struct FallDef {
  double min_base_height = 0.45;  // the base below this height is a fall [m]
  double continue_after = 1.0;    // simulated time kept after a fall, then stop [s]
  // a robot body other than the hands (world.left_hand_frame's and right_hand_frame's)
  // pressing on the wall is a fall: the robot caught by its shoulder has not recovered
  bool wall_contact = true;
};

struct OutputDef {
  int log_every = 1;          // write a log row every this many control ticks
  bool log = true;            // write log.csv
};

/// A parsed, validated scenario with its model loaded.
struct Scenario {
  std::string path;         // the YAML file
  std::string name;         // file stem unless given
  std::string description;
  std::string urdf_path;    // resolved
  std::string robot_description;  // the robot.yaml beside the URDF, or empty (robot_description.hpp)
  // its joint groups: name -> glob patterns, "@name" in a per-joint parameter map
  std::vector<std::pair<std::string, std::vector<std::string>>> joint_groups;
  std::string posture_name; // named posture it starts from
  std::shared_ptr<const control::Model> model;
  Eigen::VectorXd q0;       // initial configuration, size nq
  bool left_support = true;  // which feet the posture stands on
  bool right_support = true;
  std::vector<control::JointMotion> motions;  // scripted reference motions
  // the gait section: the walk as given, its footsteps for the start feet (checked for reach
  // and the wall), and their phases in time; all empty without a gait section
  std::optional<control::GaitDef> gait;
  std::shared_ptr<const control::FootstepPlan> walking_plan;
  std::shared_ptr<const control::GaitTimeline> gait_timeline;
  WorldDef world;
  double duration = 10.0;   // simulated time [s]
  std::uint64_t seed = 1;   // every random stream of the run derives from it
  std::vector<PushDef> pushes;
  std::vector<FaultDef> faults;  // the `faults:` section, in the file's order
  ControllerDef controller;
  std::vector<ControllerEvent> events;  // in time order
  ActuationDef actuation;
  FallDef fall;
  OutputDef output;
  CameraPresetDef camera;   // for videos and screenshots
  std::uint64_t hash = 0;   // FNV-1a of the scenario and every file it reads
};

}  // namespace pushsim::engine
