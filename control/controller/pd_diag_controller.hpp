#pragma once
// `pd_diag`: the thesis' baseline (sec. 3.5.1, Fig. 3.4): an independent-joint PD controller
// whose gains are the diagonal of the LQR-momentum gain matrix,
//     kp_j = K(j, dq_j),   kd_j = K(j, v_j),
//     tau  = tau_g(q) + kp (q_ref - q) + kd (v_ref - v)      (joints only, no base feedback)
// with the same foot guards (foot_guards.hpp). It takes the parameters of `lqr_momentum`, so
// the two can be compared on one scenario. A negative diagonal entry (the LQR can couple a
// joint against itself through the base) is clipped to 0: on its own it would destabilise the
// joint (none is negative in the shipped postures).
//
// tau_g(q) is the gravity compensation of the *measured* configuration on the context's
// supporting feet, with the same load share as the LQR's tau0 (gravity_compensation.hpp), not
// the LQR's tau0 of the reference posture. The LQR holds against gravity's configuration
// dependence (Gamma of its linearization) through its coupling terms; its diagonal alone, with
// the constant tau0, left the standing robot with a real closed-loop eigenvalue of +2.79 1/s
// (the pelvis pitching forward on the hips, the fall measured at 5.1 s), and twice or three
// times the diagonal did not fix it on one foot (docs/lqr.md). With tau_g(q) the PD only has
// to be positive on the joints: the linearized closed loop is stable for any kp, kd > 0
// (Takegaki-Arimoto's PD + gravity compensation, on the contact-consistent subspace). Where
// the feet cannot hold the measured configuration at rest (gravityCompensation() infeasible)
// it falls back to the LQR's tau0.
#include <memory>
#include <vector>

#include "control/controller/controller.hpp"
#include "control/controller/foot_guards.hpp"
#include "control/controller/lqr_params.hpp"
#include "control/model/contact.hpp"
#include "control/model/data.hpp"

namespace pushsim::control {

struct PdDiagGains {
  Eigen::VectorXd kp;    // [N m/rad], nj
  Eigen::VectorXd kd;    // [N m s/rad], nj
  Eigen::VectorXd tau0;  // the LQR's feed-forward at the reference posture [N m], nj
};

/// The diagonal PD of LQR gains. @throws std::invalid_argument if the gains are not Ok.
PdDiagGains pdDiagGains(const Model& model, const LqrGains& gains);

/// The PD as a state-feedback gain, nj x 2 nv in GainsInUse's layout: kp on the joint angles,
/// kd on the joint rates, zero on the base (the PD does not feed back the base).
Eigen::MatrixXd pdDiagGainMatrix(const Model& model, const PdDiagGains& pd);

class PdDiagController final : public Controller {
 public:
  static std::vector<ParamSpec> paramSpecs() { return lqrParamSpecs(LqrCost::Momentum); }
  /// @throws std::invalid_argument on bad parameters or when the LQR design fails.
  PdDiagController(const ControllerContext& ctx, const ParamValues& params);

  std::string_view type() const override { return "pd_diag"; }
  ParamUpdate prepareParams(const ParamValues& params) const override;
  void step(const Sensors& sensors, Command& cmd) override;
  const Telemetry& telemetry() const override { return telemetry_; }
  /// pdDiagGainMatrix of the gains in force, labelled "PD diagonal".
  GainsInUse gainsInUse() const override { return {K_.get(), "PD diagonal"}; }
  const PdDiagGains& gains() const { return gains_; }

 private:
  ControllerContext ctx_;
  const Model& model_;
  PdDiagGains gains_;
  // as a matrix for gainsInUse; replaced, not overwritten, when the gains change
  std::shared_ptr<const Eigen::MatrixXd> K_;
  CopGuard guard_;
  FootGuardsState guards_state_;
  Eigen::VectorXd q_ref_, v_ref_;
  ContactWrenchGuard wrench_guard_;
  ContactWrenchGuardData wrench_data_;
  // gravity compensation at the measured state: the supporting feet and their load shares
  Eigen::VectorXd gc_share_;  // before gc_feet_: the constructor fills both
  ContactSet gc_feet_;
  Data gc_data_;
  ContactData gc_cdata_;
  Telemetry telemetry_;
  int sig_max_error_ = 0, sig_clamps_ = 0, sig_wrench_ = 0, sig_gc_fallback_ = 0;
};

}  // namespace pushsim::control
