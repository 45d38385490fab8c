#pragma once
// The signals of the GUI's live plots, read from a SimLoop after each tick: CoM and ZMP
// (x, y), the normal contact force of each foot and hand, the push force, the desired and
// applied torque of every joint, and the CoM and ZMP references of a controller that
// publishes them (bound by telemetry name, so nothing here knows the walking controller).
#include <string>
#include <vector>

#include "app/gui/plot_history.hpp"
#include "app/runner/sim_loop.hpp"

namespace pushsim::app {

/// Channel names: com_x com_y zmp_x zmp_y fn_l_foot fn_r_foot fn_l_hand fn_r_hand push,
/// then tau_des_<joint> and tau_<joint> for every joint, in joint order, then the
/// referenceSignals() the controller's telemetry publishes, by their telemetry names, then
/// mpcSlackSignal() and controllerTimeChannel() if it publishes the slack.
std::vector<std::string> plotChannels(const control::Model& model, const control::Telemetry& telemetry);

/// The telemetry signals plotted against the measured CoM and ZMP when a controller publishes
/// them (the walking controller's references): com_ref_x com_ref_y zmp_ref_x zmp_ref_y.
const std::vector<std::string>& referenceSignals();

/// The footstep MPC's largest ZMP slack of its last solve (the walking controller with
/// planner mpc), plotted on its own: "mpc_slack".
const std::string& mpcSlackSignal();

/// The wall time of the controller's step in each tick [ms] (SimLoop's TickRecord): with the
/// MPC, its solves are the peaks every mpc_period. "controller_ms".
const std::string& controllerTimeChannel();

/// Index of the desired (applied) torque channel of joint j in plotChannels().
int desiredTorqueChannel(int j);
int appliedTorqueChannel(const control::Model& model, int j);

class PlotSampler {
 public:
  /// The hands are the bodies of frames `left_hand` and `right_hand` (the robot
  /// description's hands); a missing frame gives a channel of zeros.
  PlotSampler(const control::Model& model, const control::Telemetry& telemetry, const std::string& left_hand,
              const std::string& right_hand);
  /// Appends the loop's current tick to `history` (made with plotChannels()). No allocation.
  void sample(const SimLoop& loop, PlotHistory& history);

 private:
  int left_hand_body_ = -1;
  int right_hand_body_ = -1;
  std::vector<int> telemetry_;  // the telemetry index of each reference channel and the slack
  bool timed_ = false;          // the last channel is controllerTimeChannel()
  std::vector<float> row_;
};

}  // namespace pushsim::app
