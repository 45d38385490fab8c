#pragma once
// The standing controller of the foundation: joint PD to the reference posture plus the
// gravity-compensating torque tau0 of that posture (control/model/gravity_compensation.hpp),
// with the weight split between the supporting feet by a chosen ratio.
#include <memory>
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
  /// The joint PD as a state-feedback gain: K = [0 diag(kp) 0 diag(kd)] (nj x 2 nv), labelled
  /// "joint PD".
  GainsInUse gainsInUse() const override { return {K_.get(), "joint PD"}; }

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
  std::shared_ptr<const Eigen::MatrixXd> K_;  // kp and kd as a gain matrix, replaced on a change
  Eigen::VectorXd tau_ff_; // gravity compensation of the reference posture, or 0 [N m]
  Telemetry telemetry_;
  int sig_max_error_ = 0;
};

/// A joint PD as a state-feedback gain in GainsInUse's layout (nj x 2 nv): kp (nj) on the
/// joint angles, kd (nj) on the joint rates, zero on the base.
Eigen::MatrixXd jointPdGainMatrix(const Model& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd);

/// The joint torques that hold ctx.q_ref at rest on its supporting feet, with `left_share`
/// of the weight on the left foot in double support [N m].
/// @throws std::invalid_argument if the feet cannot hold the posture.
Eigen::VectorXd gravityCompensationTorque(const ControllerContext& ctx, double left_share);

}  // namespace pushsim::control
