#include "control/controller/posture_pd.hpp"

#include <stdexcept>

namespace pushsim::control {

std::vector<ParamSpec> PosturePd::paramSpecs() {
  return {
      {"kp", ParamSpec::Shape::PerJoint, 1, 300.0, 0.0, 1e5, "N m/rad",
       "joint stiffness towards the reference posture"},
      {"kd", ParamSpec::Shape::PerJoint, 1, 10.0, 0.0, 1e4, "N m s/rad", "joint damping"},
  };
}

PosturePd::PosturePd(const ControllerContext& ctx, const ParamValues& params)
    : model_(*ctx.model) {
  validateParams(paramSpecs(), params, model_.nj);
  if (ctx.q_ref.size() != model_.nq) {
    throw std::invalid_argument("pd_posture: reference posture has the wrong size");
  }
  q_ref_ = ctx.q_ref.tail(model_.nj);
  kp_ = params.at("kp");
  kd_ = params.at("kd");
  tau_ff_ = Eigen::VectorXd::Zero(model_.nj);
  sig_max_error_ = telemetry_.add("pd_max_joint_error");
  telemetry_.state = "standing";
}

void PosturePd::step(const Sensors& s, Command& cmd) {
  const auto q = s.q.tail(model_.nj);
  const auto qd = s.v.tail(model_.nj);
  cmd.tau = kp_.cwiseProduct(q_ref_ - q) - kd_.cwiseProduct(qd) + tau_ff_;
  telemetry_.values[sig_max_error_] = (q_ref_ - q).cwiseAbs().maxCoeff();
}

}  // namespace pushsim::control
