#pragma once
// `pd_diag`: the thesis' baseline (sec. 3.5.1, Fig. 3.4): an independent-joint PD controller
// whose gains are the diagonal of the LQR-momentum gain matrix,
//     kp_j = K(j, dq_j),   kd_j = K(j, v_j),
//     tau  = tau0 + kp (q_ref - q) + kd (v_ref - v)        (joints only, no base feedback)
// with the same feed-forward tau0 and the same foot guards (foot_guards.hpp). It takes the parameters of `lqr_momentum`, so the two can
// be compared on one scenario. A negative diagonal entry (the LQR can couple a joint against
// itself through the base) is clipped to 0: on its own it would destabilise the joint.
#include <memory>
#include <vector>

#include "control/controller/controller.hpp"
#include "control/controller/foot_guards.hpp"
#include "control/controller/lqr_params.hpp"

namespace pushsim::control {

struct PdDiagGains {
  Eigen::VectorXd kp;    // [N m/rad], nj
  Eigen::VectorXd kd;    // [N m s/rad], nj
  Eigen::VectorXd tau0;  // [N m], nj
};

/// The diagonal PD of LQR gains. @throws std::invalid_argument if the gains are not Ok.
PdDiagGains pdDiagGains(const Model& model, const LqrGains& gains);

class PdDiagController final : public Controller {
 public:
  static std::vector<ParamSpec> paramSpecs() { return lqrParamSpecs(LqrCost::Momentum); }
  /// @throws std::invalid_argument on bad parameters or when the LQR design fails.
  PdDiagController(const ControllerContext& ctx, const ParamValues& params);

  std::string_view type() const override { return "pd_diag"; }
  ParamUpdate prepareParams(const ParamValues& params) const override;
  void step(const Sensors& sensors, Command& cmd) override;
  const Telemetry& telemetry() const override { return telemetry_; }
  const PdDiagGains& gains() const { return gains_; }

 private:
  ControllerContext ctx_;
  const Model& model_;
  PdDiagGains gains_;
  CopGuard guard_;
  FootGuardsState guards_state_;
  Eigen::VectorXd q_ref_, v_ref_;
  ContactWrenchGuard wrench_guard_;
  ContactWrenchGuardData wrench_data_;
  Telemetry telemetry_;
  int sig_max_error_ = 0, sig_clamps_ = 0;
};

}  // namespace pushsim::control
