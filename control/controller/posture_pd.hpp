#pragma once
// The standing controller of the foundation: joint PD to the reference posture plus the
// gravity-compensating torque tau0 of that posture (control/model/gravity_compensation.hpp),
// with the weight split between the supporting feet by a chosen ratio.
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
  ParamUpdate prepareParams(const ParamValues& params) const override;
  const Telemetry& telemetry() const override { return telemetry_; }

  /// The feed-forward torque added to the PD term [N m], size nj.
  const Eigen::VectorXd& feedForward() const { return tau_ff_; }

 private:
  ControllerContext ctx_;
  const Model& model_;
  Eigen::VectorXd q0_;     // the reference posture, size nq
  std::vector<JointMotion> motions_;
  Eigen::VectorXd q_ref_;  // reference now, size nq
  Eigen::VectorXd v_ref_;  // its rate, size nv
  Eigen::VectorXd kp_;     // [N m/rad]
  Eigen::VectorXd kd_;     // [N m s/rad]
  Eigen::VectorXd tau_ff_; // gravity compensation of the reference posture, or 0 [N m]
  Telemetry telemetry_;
  int sig_max_error_ = 0;
};

/// The joint torques that hold ctx.q_ref at rest on its supporting feet, with `left_share`
/// of the weight on the left foot in double support [N m].
/// @throws std::invalid_argument if the feet cannot hold the posture.
Eigen::VectorXd gravityCompensationTorque(const ControllerContext& ctx, double left_share);

}  // namespace pushsim::control
