#pragma once
// The frame pushsim records most: the shipped humanoid (assets/humanoid, 33 visuals, 29 of
// them meshes) standing beside a wall with a 5 x 4 grid of hand-contact candidates, a push
// arrow with its label, contact force arrows at both feet and the hand, the CoM with its
// ground projection, ZMP, CoPs, support polygon, planned footsteps, CoM/ZMP previews and
// the three-line text overlay, seen by the default video camera.
#include <Eigen/Core>
#include <string>

#include "control/model/data.hpp"
#include "control/model/model.hpp"
#include "engine/render/scene.hpp"

namespace pushsim::bench {

class HumanoidScene {
 public:
  /// Loads assets/humanoid/humanoid.urdf and its "stand" posture.
  /// @throws std::runtime_error naming the file if either cannot be read.
  HumanoidScene();

  /// The scene at time t [s]: the arm reaches for the wall and the push grows and fades
  /// with t, so consecutive frames differ.
  engine::Scene at(double t);

  int visualCount() const { return static_cast<int>(model_.visuals.size()); }

 private:
  control::Model model_;
  control::Data data_;
  Eigen::VectorXd q_stand_;
};

}  // namespace pushsim::bench
