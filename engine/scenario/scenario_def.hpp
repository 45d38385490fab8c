#pragma once
// A scenario: everything one experiment needs, as validated plain data (scenarios/*.yaml).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "control/controller/param_spec.hpp"
#include "control/model/model.hpp"
#include "engine/world/push.hpp"
#include "engine/world/world_def.hpp"

namespace pushsim::engine {

struct ControllerDef {
  std::string type = "pd_posture";
  control::ParamValues params;  // complete: defaults filled in, validated
};

struct FallDef {
  double min_base_height = 0.45;  // the base below this height is a fall [m]
  double continue_after = 1.0;    // simulated time kept after a fall, then stop [s]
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
  std::string posture_name; // named posture it starts from
  std::shared_ptr<const control::Model> model;
  Eigen::VectorXd q0;       // initial configuration, size nq
  bool left_support = true;  // which feet the posture stands on
  bool right_support = true;
  WorldDef world;
  double duration = 10.0;   // simulated time [s]
  std::uint64_t seed = 1;   // every random stream of the run derives from it
  std::vector<PushDef> pushes;
  ControllerDef controller;
  FallDef fall;
  OutputDef output;
  std::uint64_t hash = 0;   // FNV-1a of the scenario and every file it reads
};

}  // namespace pushsim::engine
