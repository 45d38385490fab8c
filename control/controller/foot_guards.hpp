#pragma once
// The foot guards that the LQR controllers (lqr, lqr_momentum, pd_diag) apply to their
// torques each tick, in one place:
//   1. in double support, the contact wrench guard (contact_wrench_guard.hpp): the smallest
//      torque change after which the model predicts that both feet push and keep their CoP in
//      their soles;
//   2. on one foot, or when (1) is infeasible, the CoP clamp of the ankles from the measured
//      foot forces (cop_guard.hpp).
// Measured (docs/lqr.md): in double support (1) alone recovers the most; adding (2) after it
// lost 5 N s from behind. On one foot (2) alone recovered 1-2 N s more than (1).
#include <Eigen/Core>

#include "control/controller/contact_wrench_guard.hpp"
#include "control/controller/controller.hpp"
#include "control/controller/cop_guard.hpp"

namespace pushsim::control {

struct FootGuardsState {
  CopGuardState cop;
  FootReading readings[2];  // of the CoP guard's feet
};

struct FootGuardsOutcome {
  WrenchGuardOutcome wrench = WrenchGuardOutcome::Off;
  int ankle_clamps = 0;  // torques the CoP clamp changed
};

/// Guards tau (nj) in place. No allocation.
FootGuardsOutcome applyFootGuards(const Model& model, const ControllerContext& ctx,
                                  const ContactWrenchGuard& wrench_guard,
                                  ContactWrenchGuardData& wrench_data, const CopGuard& cop_guard,
                                  FootGuardsState& state, const Sensors& sensors,
                                  Eigen::VectorXd& tau);

}  // namespace pushsim::control
