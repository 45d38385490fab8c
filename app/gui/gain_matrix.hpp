#pragma once
// The state-feedback gain matrix of the running controller, tau = tau0 - K x with the state
// x = [q [-] q_ref (nv); v - v_ref (nv)], for the GUI's heatmap (thesis Fig. 4.2 layout:
// rows are joints, columns are states grouped as base, then joints).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "control/controller/controller.hpp"
#include "engine/scenario/scenario_def.hpp"

namespace pushsim::app {

struct GainMatrix {
  std::string title;              // e.g. "K of lqr_momentum"
  Eigen::MatrixXd K;              // nj x 2 nv
  std::vector<std::string> rows;  // joint names
  std::vector<std::string> cols;  // base_x ... base_rz, joints; then the same as rates
  std::vector<int> col_breaks;    // columns where a new group starts (for separators)
  std::vector<int> row_breaks;    // rows where a new limb starts (jointLimbs)
};

/// Per joint, the limb its heatmap row is grouped by: the robot description's joint group
/// (robot.yaml `joint_groups`, "" for none) and the side of the chain it is on ("left legs",
/// "right arms", "torso"); a new group of rows starts where the limb changes.
std::vector<std::string> jointLimbs(const engine::Scenario& scenario);

/// The gains `controller` uses now (Controller::gainsInUse: the LQR's, the one-foot law's,
/// the walking controller's current gain set, PD-diag's diagonal, pd_posture's joint PD as
/// K = [0 diag(kp) 0 diag(kd)]), or nullptr if it has none or its K is not nj x 2 nv.
/// `limbs` from jointLimbs().
std::shared_ptr<const GainMatrix> controllerGains(const control::Controller& controller,
                                                  const control::Model& model,
                                                  const std::vector<std::string>& limbs);

/// Something that changes when the controller's gains change other than through its
/// parameters (the gain matrix in use); null if nothing does.
const void* gainsIdentity(const control::Controller& controller);

/// Column and row labels and group breaks for a model and its jointLimbs() (used by
/// controllerGains()).
void labelGains(const control::Model& model, const std::vector<std::string>& limbs, GainMatrix& gains);

}  // namespace pushsim::app
