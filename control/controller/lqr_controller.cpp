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
      wrench_data_(*ctx.model, wrench_guard_) {
  checkGainsFor(model_, *gains_, type());
  sig_dq_ = telemetry_.add("lqr_position_error");
  sig_v_ = telemetry_.add("lqr_velocity_error");
  sig_fb_ = telemetry_.add("lqr_feedback_torque");
  sig_updates_ = telemetry_.add("lqr_gain_updates");
  sig_clamps_ = telemetry_.add("cop_guard_clamps");
  sig_wrench_ = telemetry_.add("wrench_guard");  // WrenchGuardOutcome: 0 off ... 4 model error
  telemetry_.state = "balancing";
}

Controller::ParamUpdate LqrController::prepareParams(const ParamValues& params) const {
  std::shared_ptr<const LqrGains> gains = computeLqrGains(ctx_, cost_, params);
  checkGainsFor(model_, *gains, type());
  CopGuard guard = copGuardFromParams(ctx_, params);
  ContactWrenchGuard wrench_guard = wrenchGuardFromParams(ctx_, params);
  return [gains, guard = std::move(guard), wrench_guard = std::move(wrench_guard)](Controller& c) {
    auto& lqr = static_cast<LqrController&>(c);
    lqr.setGains(gains);
    lqr.guard_ = guard;
    lqr.wrench_guard_ = wrench_guard;  // same feet and sizes: wrench_data_ stays valid
  };
}

void LqrController::setGains(std::shared_ptr<const LqrGains> gains) {
  if (!gains) throw std::invalid_argument(std::string(type()) + ": no gains given");
  checkGainsFor(model_, *gains, type());
  gains_ = std::move(gains);
  ++updates_;
}

void LqrController::step(const Sensors& s, Command& cmd) {
  const LqrGains& g = *gains_;
  if (!motions_.empty()) referenceAt(model_, motions_, ctx_.q_ref, s.t, q_ref_, v_ref_);
  lqrLaw(model_, g.K, g.tau0, q_ref_, v_ref_, s.q, s.v, ws_, cmd.tau);
  const int nv = model_.nv;
  telemetry_.values[sig_fb_] = (cmd.tau - g.tau0).norm();
  const FootGuardsOutcome guarded =
      applyFootGuards(model_, ctx_, wrench_guard_, wrench_data_, guard_, guards_state_, s, cmd.tau);
  telemetry_.values[sig_clamps_] = guarded.ankle_clamps;
  telemetry_.values[sig_wrench_] = static_cast<double>(guarded.wrench);
  telemetry_.values[sig_dq_] = ws_.x.head(nv).norm();
  telemetry_.values[sig_v_] = ws_.x.tail(nv).norm();
  telemetry_.values[sig_updates_] = updates_;
}

}  // namespace pushsim::control
