#include "control/controller/foot_guards.hpp"

#include "control/controller/lqr_params.hpp"

namespace pushsim::control {

FootGuardsOutcome applyFootGuards(const Model& model, const ControllerContext& ctx,
                                  const ContactWrenchGuard& wrench_guard,
                                  ContactWrenchGuardData& wrench_data, const CopGuard& cop_guard,
                                  FootGuardsState& state, const Sensors& sensors,
                                  Eigen::VectorXd& tau) {
  FootGuardsOutcome out;
  out.wrench = applyContactWrenchGuard(model, wrench_guard, wrench_data, sensors.q, sensors.v, tau);
  if (out.wrench == WrenchGuardOutcome::Satisfied || out.wrench == WrenchGuardOutcome::Corrected) {
    // the clamp's memory of the torques it let through is stale from now on
    state.cop.has_prev = false;
    return out;
  }
  supportFootReadings(ctx, sensors, state.readings);
  out.ankle_clamps = applyCopGuard(cop_guard, state.readings, state.cop, tau);
  return out;
}

}  // namespace pushsim::control
