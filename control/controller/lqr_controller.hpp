#pragma once
// The contact-consistent full-dynamics LQR balance controller of thesis ch. 3, types `lqr`
// (plain cost on base pose and joints) and `lqr_momentum` (CoM and centroidal momentum,
// eqs. 3.27-3.31). Each tick:
//     q_ref, v_ref = referenceAt(t)   (scripted motions of the posture, or the posture)
//     tau = tau0 - K [q [-] q_ref; v - v_ref]                                   (3.20)
// with K and tau0 designed for the context's posture and supporting feet (double or single
// support). The feet are then guarded: in double support by the contact wrench guard
// (contact_wrench_guard.hpp), on one foot, or when that guard is infeasible, by the CoP clamp
// (cop_guard.hpp). With `one_foot_recovery` the controller in double support also switches to
// one-foot gains when a sideways push needs it, and back (support_switch.hpp,
// one_foot_recovery.hpp). Live tuning: prepareParams() designs new gains (milliseconds, any
// thread) and returns the update that swaps them in between two ticks.
#include <memory>
#include <vector>

#include "control/controller/controller.hpp"
#include "control/controller/foot_guards.hpp"
#include "control/controller/lqr_params.hpp"
#include "control/controller/one_foot_recovery.hpp"
#include "control/controller/support_switch.hpp"
#include "control/lqr/lqr_law.hpp"

namespace pushsim::control {

class LqrController final : public Controller {
 public:
  /// @throws std::invalid_argument on bad parameters or when the design fails (the message
  ///   names the status: infeasible posture, CARE failure, sampled instability).
  LqrController(const ControllerContext& ctx, LqrCost cost, const ParamValues& params);

  std::string_view type() const override { return cost_ == LqrCost::Plain ? "lqr" : "lqr_momentum"; }
  /// Designs the gains of `params` (computeLqrGains); the update installs them.
  /// @throws std::invalid_argument on bad parameters or a failed design.
  ParamUpdate prepareParams(const ParamValues& params) const override;
  void step(const Sensors& sensors, Command& cmd) override;
  const Telemetry& telemetry() const override { return telemetry_; }
  GainsInUse gainsInUse() const override;

  /// Between ticks: use these gains from the next tick on (e.g. from computeLqrGains()).
  /// @throws std::invalid_argument if they are not Ok or were designed for another model.
  void setGains(std::shared_ptr<const LqrGains> gains);
  const LqrGains& gains() const { return *gains_; }
  const CopGuard& copGuard() const { return guard_; }
  const ContactWrenchGuard& wrenchGuard() const { return wrench_guard_; }
  LqrCost cost() const { return cost_; }
  /// The one-foot recovery design, or nullptr when it is off.
  const OneFootRecovery* oneFootRecovery() const { return recovery_.get(); }
  const SupportSwitchState& supportState() const { return support_; }

 private:
  // law 0 is the double-support law, 1 + Stance the one-foot laws
  void advanceSupport(const Sensors& s);
  // one law's guarded torque; `report`: publish its telemetry (the feedback torque before the
  // guards, the guards' outcome, the state errors)
  void lawTorque(int law, const Sensors& s, const Eigen::VectorXd& q_ref,
                 const Eigen::VectorXd& v_ref, bool report, Eigen::VectorXd& tau);

  ControllerContext ctx_;  // what the gains are designed from
  const Model& model_;
  LqrCost cost_;
  std::shared_ptr<const LqrGains> gains_;
  CopGuard guard_;
  FootGuardsState guards_state_;
  std::vector<JointMotion> motions_;
  Eigen::VectorXd q_ref_, v_ref_;
  LqrLawWorkspace ws_;
  ContactWrenchGuard wrench_guard_;
  ContactWrenchGuardData wrench_data_;
  // one-foot recovery: the design (nullptr: off), the phase, the one-foot guards' state and the
  // blend from the law in use before the last switch
  std::shared_ptr<const OneFootRecovery> recovery_;
  SupportSwitchState support_;
  int law_ = 0;
  FootGuardsState one_foot_guards_[2];
  std::unique_ptr<ContactWrenchGuardData> one_foot_wrench_data_[2];
  Data dcm_data_;
  int blend_from_ = 0;
  double t_blend_ = 0.0;
  Eigen::VectorXd q_ref_blend_, q_ref_last_, v_zero_, tau_blend_;
  Telemetry telemetry_;
  int sig_dq_ = 0, sig_v_ = 0, sig_fb_ = 0, sig_updates_ = 0, sig_clamps_ = 0, sig_wrench_ = 0;
  int sig_phase_ = 0, sig_stance_ = 0;
  int updates_ = 0;
};

/// Checks that gains can drive `model`: status Ok and the sizes of K and tau0.
/// @throws std::invalid_argument naming the controller type and the problem.
void checkGainsFor(const Model& model, const LqrGains& gains, std::string_view type);

}  // namespace pushsim::control
