#include "control/controller/pd_diag_controller.hpp"

#include <algorithm>
#include <stdexcept>

#include "control/controller/lqr_controller.hpp"

namespace pushsim::control {

PdDiagGains pdDiagGains(const Model& model, const LqrGains& gains) {
  checkGainsFor(model, gains, "pd_diag");
  const int nv = model.nv;
  PdDiagGains pd;
  pd.kp.resize(model.nj);
  pd.kd.resize(model.nj);
  for (int j = 0; j < model.nj; ++j) {
    pd.kp[j] = std::max(0.0, gains.K(j, 6 + j));
    pd.kd[j] = std::max(0.0, gains.K(j, nv + 6 + j));
  }
  pd.tau0 = gains.tau0;
  return pd;
}

PdDiagController::PdDiagController(const ControllerContext& ctx, const ParamValues& params)
    : ctx_(ctx),
      model_(*ctx.model),
      gains_(pdDiagGains(*ctx.model, *computeLqrGains(ctx, LqrCost::Momentum, params))),
      guard_(copGuardFromParams(ctx, params)),
      q_ref_(ctx.q_ref),
      v_ref_(Eigen::VectorXd::Zero(ctx.model->nv)),
      wrench_guard_(wrenchGuardFromParams(ctx, params)),
      wrench_data_(*ctx.model, wrench_guard_) {
  sig_max_error_ = telemetry_.add("pd_max_joint_error");
  sig_clamps_ = telemetry_.add("cop_guard_clamps");
  telemetry_.state = "balancing";
}

Controller::ParamUpdate PdDiagController::prepareParams(const ParamValues& params) const {
  PdDiagGains gains = pdDiagGains(model_, *computeLqrGains(ctx_, LqrCost::Momentum, params));
  CopGuard guard = copGuardFromParams(ctx_, params);
  ContactWrenchGuard wrench_guard = wrenchGuardFromParams(ctx_, params);
  return [gains = std::move(gains), guard = std::move(guard),
          wrench_guard = std::move(wrench_guard)](Controller& c) {
    auto& pd = static_cast<PdDiagController&>(c);
    pd.gains_ = gains;
    pd.guard_ = guard;
    pd.wrench_guard_ = wrench_guard;
  };
}

void PdDiagController::step(const Sensors& s, Command& cmd) {
  const PdDiagGains& g = gains_;
  if (!ctx_.motions.empty()) referenceAt(model_, ctx_.motions, ctx_.q_ref, s.t, q_ref_, v_ref_);
  const int nj = model_.nj;
  const auto e = q_ref_.tail(nj) - s.q.tail(nj);
  const auto ed = v_ref_.tail(nj) - s.v.tail(nj);
  cmd.tau = g.tau0 + g.kp.cwiseProduct(e) + g.kd.cwiseProduct(ed);
  telemetry_.values[sig_max_error_] = e.cwiseAbs().maxCoeff();
  telemetry_.values[sig_clamps_] =
      applyFootGuards(model_, ctx_, wrench_guard_, wrench_data_, guard_, guards_state_, s, cmd.tau)
          .ankle_clamps;
}

}  // namespace pushsim::control
