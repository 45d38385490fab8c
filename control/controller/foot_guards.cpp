#include "control/controller/foot_guards.hpp"

namespace pushsim::control {
namespace {

// the foot readings of the context's supporting feet in CopGuard order (left first)
void supportFootReadings(const ControllerContext& ctx, const Sensors& s, FootReading* out) {
  int i = 0;
  if (ctx.left_support) out[i++] = {s.left_foot_normal_force, s.left_foot_cop_W};
  if (ctx.right_support) out[i] = {s.right_foot_normal_force, s.right_foot_cop_W};
}

}  // namespace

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
