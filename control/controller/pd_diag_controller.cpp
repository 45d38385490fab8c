#include "control/controller/pd_diag_controller.hpp"

#include <algorithm>
#include <stdexcept>

#include "control/controller/lqr_controller.hpp"
#include "control/controller/posture_pd.hpp"
#include "control/controller/support_contacts.hpp"
#include "control/model/gravity_compensation.hpp"

namespace pushsim::control {
namespace {

ContactSet supportSet(const ControllerContext& ctx, const ParamValues& params, Eigen::VectorXd& share) {
  std::vector<ContactDef> defs;
  supportContacts(ctx, params.at("left_load_share")[0], defs, share);
  return makeContactSet(*ctx.model, defs);
}

}  // namespace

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

Eigen::MatrixXd pdDiagGainMatrix(const Model& model, const PdDiagGains& pd) {
  return jointPdGainMatrix(model, pd.kp, pd.kd);
}

PdDiagController::PdDiagController(const ControllerContext& ctx, const ParamValues& params)
    : ctx_(ctx),
      model_(*ctx.model),
      gains_(pdDiagGains(*ctx.model, *computeLqrGains(ctx, LqrCost::Momentum, params))),
      K_(std::make_shared<const Eigen::MatrixXd>(pdDiagGainMatrix(*ctx.model, gains_))),
      guard_(copGuardFromParams(ctx, params)),
      q_ref_(ctx.q_ref),
      v_ref_(Eigen::VectorXd::Zero(ctx.model->nv)),
      wrench_guard_(wrenchGuardFromParams(ctx, params)),
      wrench_data_(*ctx.model, wrench_guard_),
      gc_feet_(supportSet(ctx, params, gc_share_)),
      gc_data_(*ctx.model),
      gc_cdata_(*ctx.model, gc_feet_) {
  sig_max_error_ = telemetry_.add("pd_max_joint_error");
  sig_clamps_ = telemetry_.add("cop_guard_clamps");
  sig_wrench_ = telemetry_.add("wrench_guard");  // WrenchGuardOutcome: 0 off ... 4 model error
  sig_gc_fallback_ = telemetry_.add("gravity_compensation_fallback");  // 1: the LQR's tau0
  telemetry_.state = "balancing";
}

Controller::ParamUpdate PdDiagController::prepareParams(const ParamValues& params) const {
  PdDiagGains gains = pdDiagGains(model_, *computeLqrGains(ctx_, LqrCost::Momentum, params));
  CopGuard guard = copGuardFromParams(ctx_, params);
  ContactWrenchGuard wrench_guard = wrenchGuardFromParams(ctx_, params);
  Eigen::VectorXd share;
  supportSet(ctx_, params, share);  // same feet: only the load share can change
  // made while the old matrix lives, so that its address differs (GainsInUse)
  auto K = std::make_shared<const Eigen::MatrixXd>(pdDiagGainMatrix(model_, gains));
  return [gains = std::move(gains), K = std::move(K), guard = std::move(guard),
          wrench_guard = std::move(wrench_guard), share = std::move(share)](Controller& c) {
    auto& pd = static_cast<PdDiagController&>(c);
    pd.gains_ = gains;
    pd.K_ = K;
    pd.guard_ = guard;
    pd.wrench_guard_ = wrench_guard;
    pd.gc_share_ = share;
  };
}

void PdDiagController::step(const Sensors& s, Command& cmd) {
  const PdDiagGains& g = gains_;
  if (!ctx_.motions.empty()) referenceAt(model_, ctx_.motions, ctx_.q_ref, s.t, q_ref_, v_ref_);
  const int nj = model_.nj;
  const auto e = q_ref_.tail(nj) - s.q.tail(nj);
  const auto ed = v_ref_.tail(nj) - s.v.tail(nj);
  // the gravity compensation of the measured configuration (see the header)
  const bool held = gravityCompensation(model_, gc_data_, gc_feet_, gc_cdata_, s.q, gc_share_).feasible;
  cmd.tau = held ? gc_cdata_.tau0 : g.tau0;
  cmd.tau += g.kp.cwiseProduct(e) + g.kd.cwiseProduct(ed);
  telemetry_.values[sig_max_error_] = e.cwiseAbs().maxCoeff();
  telemetry_.values[sig_gc_fallback_] = held ? 0.0 : 1.0;
  const FootGuardsOutcome guarded =
      applyFootGuards(model_, ctx_, wrench_guard_, wrench_data_, guard_, guards_state_, s, cmd.tau);
  telemetry_.values[sig_clamps_] = guarded.ankle_clamps;
  telemetry_.values[sig_wrench_] = static_cast<double>(guarded.wrench);
}

}  // namespace pushsim::control
