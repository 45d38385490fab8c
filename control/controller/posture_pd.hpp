#pragma once
// The standing controller of the foundation: joint PD to the reference posture, with an
// optional feed-forward torque (gravity compensation once the dynamics model provides it).
#include <vector>

#include "control/controller/controller.hpp"
#include "control/controller/param_spec.hpp"

namespace pushsim::control {

class PosturePd final : public Controller {
 public:
  static std::vector<ParamSpec> paramSpecs();
  /// @throws std::invalid_argument on bad parameters.
  PosturePd(const ControllerContext& ctx, const ParamValues& params);

  std::string_view type() const override { return "pd_posture"; }
  void step(const Sensors& sensors, Command& cmd) override;
  const Telemetry& telemetry() const override { return telemetry_; }

  /// Joint torques added to the PD term [N m], size nj.
  void setFeedForward(const Eigen::VectorXd& tau_ff) { tau_ff_ = tau_ff; }

 private:
  const Model& model_;
  Eigen::VectorXd q_ref_;  // joint angles to hold [rad], size nj
  Eigen::VectorXd kp_;     // [N m/rad]
  Eigen::VectorXd kd_;     // [N m s/rad]
  Eigen::VectorXd tau_ff_; // [N m]
  Telemetry telemetry_;
  int sig_max_error_ = 0;
};

}  // namespace pushsim::control
