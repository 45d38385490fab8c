#include "control/controller/lqr_controller.hpp"

#include <stdexcept>
#include <string>

namespace pushsim::control {

void checkGainsFor(const Model& model, const LqrGains& gains, std::string_view type) {
  const std::string name(type);
  if (gains.status != LqrStatus::Ok) {
    throw std::invalid_argument(name + ": LQR design failed (" + toString(gains.status) +
                                "): " + gains.message);
  }
  if (gains.K.rows() != model.nj || gains.K.cols() != 2 * model.nv ||
      gains.tau0.size() != model.nj || gains.q0.size() != model.nq) {
    throw std::invalid_argument(name + ": the gains were designed for another model");
  }
}

LqrController::LqrController(const ControllerContext& ctx, LqrCost cost, const ParamValues& params)
    : ctx_(ctx),
      model_(*ctx.model),
      cost_(cost),
      gains_(computeLqrGains(ctx, cost, params)),
      guard_(copGuardFromParams(ctx, params)),
      motions_(ctx.motions),
      q_ref_(ctx.q_ref),
      v_ref_(Eigen::VectorXd::Zero(ctx.model->nv)),
      ws_(*ctx.model),
      wrench_guard_(wrenchGuardFromParams(ctx, params)),
      wrench_data_(*ctx.model, wrench_guard_),
      recovery_(makeOneFootRecovery(ctx, cost, params)),
      dcm_data_(*ctx.model),
      q_ref_blend_(ctx.q_ref),
      q_ref_last_(ctx.q_ref),
      v_zero_(Eigen::VectorXd::Zero(ctx.model->nv)),
      tau_blend_(Eigen::VectorXd::Zero(ctx.model->nj)) {
  checkGainsFor(model_, *gains_, type());
  if (ctx.left_support && ctx.right_support) {
    // one-foot guards have the same sizes whatever the parameters: built once, so that live
    // tuning can switch the recovery on
    for (const Stance stance : {Stance::Left, Stance::Right}) {
      ControllerContext one = ctx;
      one.left_support = stance == Stance::Left;
      one.right_support = stance == Stance::Right;
      one_foot_wrench_data_[static_cast<int>(stance)] =
          std::make_unique<ContactWrenchGuardData>(model_, wrenchGuardFromParams(one, params));
    }
  }
  sig_dq_ = telemetry_.add("lqr_position_error");
  sig_v_ = telemetry_.add("lqr_velocity_error");
  sig_fb_ = telemetry_.add("lqr_feedback_torque");
  sig_updates_ = telemetry_.add("lqr_gain_updates");
  sig_clamps_ = telemetry_.add("cop_guard_clamps");
  sig_wrench_ = telemetry_.add("wrench_guard");  // WrenchGuardOutcome: 0 off ... 4 model error
  sig_phase_ = telemetry_.add("support_phase");  // SupportPhase: 0 double ... 3 shifting back
  sig_stance_ = telemetry_.add("stance_foot");    // 0 both, 1 left, 2 right
  telemetry_.state.reserve(32);  // the phase names: no allocation in step()
  telemetry_.state = "balancing";
}

Controller::ParamUpdate LqrController::prepareParams(const ParamValues& params) const {
  std::shared_ptr<const LqrGains> gains = computeLqrGains(ctx_, cost_, params);
  checkGainsFor(model_, *gains, type());
  CopGuard guard = copGuardFromParams(ctx_, params);
  ContactWrenchGuard wrench_guard = wrenchGuardFromParams(ctx_, params);
  std::shared_ptr<const OneFootRecovery> recovery = makeOneFootRecovery(ctx_, cost_, params);
  return [gains, guard = std::move(guard), wrench_guard = std::move(wrench_guard),
          recovery = std::move(recovery)](Controller& c) {
    auto& lqr = static_cast<LqrController&>(c);
    lqr.setGains(gains);
    lqr.guard_ = guard;
    lqr.wrench_guard_ = wrench_guard;  // same feet and sizes: wrench_data_ stays valid
    lqr.recovery_ = recovery;
    // a new recovery design carries the phase on (same stances, new gains); without one the
    // controller is back in double support at once (a one-foot law it ran is gone)
    if (!recovery && lqr.support_.phase != SupportPhase::Double) {
      lqr.support_ = {SupportPhase::Double, lqr.support_.stance, 0.0};
      lqr.law_ = 0;
      lqr.blend_from_ = 0;
      lqr.q_ref_ = lqr.ctx_.q_ref;
      lqr.v_ref_.setZero();
    }
  };
}

GainsInUse LqrController::gainsInUse() const {
  if (law_ == 0) return {&gains_->K, "double support"};
  return {&recovery_->laws[law_ - 1].gains->K, law_ == 1 ? "left stance" : "right stance"};
}

void LqrController::setGains(std::shared_ptr<const LqrGains> gains) {
  if (!gains) throw std::invalid_argument(std::string(type()) + ": no gains given");
  checkGainsFor(model_, *gains, type());
  gains_ = std::move(gains);
  ++updates_;
}

void LqrController::advanceSupport(const Sensors& s) {
  const OneFootRecovery& rec = *recovery_;
  const double dcm = lateralDcm(model_, dcm_data_, rec, s.q, s.v);
  support_ = nextSupportPhase(rec.switching, support_, s.t, dcm, s.left_foot_normal_force,
                              s.right_foot_normal_force);
  if (support_.phase != SupportPhase::Double) {
    phaseReference(model_, rec, support_, ctx_.q_ref, s.t, q_ref_, v_ref_);
  }
}

void LqrController::lawTorque(int law, const Sensors& s, const Eigen::VectorXd& q_ref,
                              const Eigen::VectorXd& v_ref, bool report, Eigen::VectorXd& tau) {
  FootGuardsOutcome guarded;
  if (law == 0) {
    const LqrGains& g = *gains_;
    lqrLaw(model_, g.K, g.tau0, q_ref, v_ref, s.q, s.v, ws_, tau);
    if (report) telemetry_.values[sig_fb_] = (tau - g.tau0).norm();
    guarded = applyFootGuards(model_, ctx_, wrench_guard_, wrench_data_, guard_, guards_state_, s, tau);
  } else {
    const OneFootLaw& one = recovery_->laws[law - 1];
    const LqrGains& g = *one.gains;
    lqrLaw(model_, g.K, g.tau0, q_ref, v_ref, s.q, s.v, ws_, tau);
    if (report) telemetry_.values[sig_fb_] = (tau - g.tau0).norm();
    guarded = applyFootGuards(model_, one.ctx, one.wrench_guard, *one_foot_wrench_data_[law - 1],
                              one.cop_guard, one_foot_guards_[law - 1], s, tau);
  }
  if (!report) return;
  telemetry_.values[sig_clamps_] = guarded.ankle_clamps;
  telemetry_.values[sig_wrench_] = static_cast<double>(guarded.wrench);
  telemetry_.values[sig_dq_] = ws_.x.head(model_.nv).norm();
  telemetry_.values[sig_v_] = ws_.x.tail(model_.nv).norm();
}

void LqrController::step(const Sensors& s, Command& cmd) {
  if (recovery_) {
    q_ref_last_ = q_ref_;
    advanceSupport(s);
  }
  if (support_.phase == SupportPhase::Double) {
    if (!motions_.empty()) {
      referenceAt(model_, motions_, ctx_.q_ref, s.t, q_ref_, v_ref_);
    } else if (recovery_) {
      q_ref_ = ctx_.q_ref;
      v_ref_.setZero();
    }
  }
  const int law = onOneFoot(support_.phase) ? 1 + static_cast<int>(support_.stance) : 0;
  if (law != law_) {
    // blend from the law that ran, held at its last reference
    blend_from_ = law_;
    t_blend_ = s.t;
    q_ref_blend_ = q_ref_last_;
    (law == 0 ? guards_state_ : one_foot_guards_[law - 1]).cop.has_prev = false;
    law_ = law;
  }
  lawTorque(law, s, q_ref_, v_ref_, true, cmd.tau);
  telemetry_.values[sig_updates_] = updates_;
  telemetry_.values[sig_phase_] = static_cast<double>(support_.phase);
  telemetry_.values[sig_stance_] = law;
  if (recovery_ && blend_from_ != law) {
    const double a = (s.t - t_blend_) / recovery_->blend_time;
    if (a < 1.0) {
      lawTorque(blend_from_, s, q_ref_blend_, v_zero_, false, tau_blend_);
      cmd.tau = a * cmd.tau + (1.0 - a) * tau_blend_;
    } else {
      blend_from_ = law;
    }
  }
  telemetry_.state = support_.phase == SupportPhase::Double ? "balancing" : toString(support_.phase);
}

}  // namespace pushsim::control
