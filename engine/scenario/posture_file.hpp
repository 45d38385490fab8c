#pragma once
// Named postures of a robot (assets/<robot>/postures.yaml):
// postures:
//   <name>:
//       base_position: [x, y, z]             # pelvis origin in world [m]
//       base_orientation: [w, x, y, z]       # unit quaternion
//       support: [left, right]               # feet on the ground (optional, default both)
//       joints: {<joint>: <angle [rad]>, ...}  # every actuated joint
#include <Eigen/Core>
#include <string>

#include "control/model/model.hpp"

namespace pushsim::engine {

struct Posture {
  std::string name;
  Eigen::VectorXd q;  // size nq, Model conventions
  bool left_support = true;
  bool right_support = true;
};

/// @throws ScenarioError naming file:line:col and the key.
Posture loadPosture(const std::string& path, const std::string& name, const control::Model& model);

}  // namespace pushsim::engine
