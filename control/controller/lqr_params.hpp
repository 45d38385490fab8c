#pragma once
// Parameters of the LQR controllers (`lqr`, `lqr_momentum`, `pd_diag`) as ParamSpecs, and the
// pure function from a controller context and parameter values to gains. A GUI worker thread
// calls computeLqrGains() while a slider moves and hands the result to the running
// controller's setGains(); nothing here touches a running controller.
//
// Costs (control/lqr/lqr_cost.hpp) are diagonal here: every Vector/PerJoint parameter is the
// diagonal of its weight matrix. R is given relative to each joint's effort limit (Bryson's
// rule): R_jj = R[j] / effort_j^2, so R[j] = 1 makes the full torque of any joint cost 1;
// `R_acc` adds R_acc * Phi_jj^2 (LqrProblem::R_acceleration), the cost of the acceleration the
// torque causes, so that light links stay slow enough for the 1 ms sampled law (docs/lqr.md).
#include <memory>
#include <vector>

#include "control/controller/controller.hpp"
#include "control/controller/cop_guard.hpp"
#include "control/controller/contact_wrench_guard.hpp"
#include "control/controller/param_spec.hpp"
#include "control/controller/support_contacts.hpp"
#include "control/lqr/lqr_design.hpp"

namespace pushsim::control {

/// The parameters of `lqr` (LqrCost::Plain) or `lqr_momentum` (LqrCost::Momentum).
std::vector<ParamSpec> lqrParamSpecs(LqrCost cost);

/// The design problem for the context's posture and supports.
/// @throws std::invalid_argument on parameters that fail validateParams(), or no support.
LqrProblem lqrProblemFromParams(const ControllerContext& ctx, LqrCost cost,
                                const ParamValues& params);

/// The CoP guard of the context's supporting feet with the `cop_guard` and `cop_margin`
/// parameters. @throws std::invalid_argument as makeFootGuard().
CopGuard copGuardFromParams(const ControllerContext& ctx, const ParamValues& params);

/// The contact wrench guard of the context's supporting feet with the `cop_guard`,
/// `wrench_guard`, `cop_margin` and `min_foot_force` parameters. Enabled in double support only: on one foot
/// the measured-CoP clamp of copGuardFromParams() recovered more (docs/lqr.md).
/// @throws std::invalid_argument as makeContactWrenchGuard().
ContactWrenchGuard wrenchGuardFromParams(const ControllerContext& ctx, const ParamValues& params);

/// params -> gains (gravity compensation, linearization, CARE). Takes ~10-30 ms.
/// The status of the result says whether the gains can be used.
/// @throws std::invalid_argument as lqrProblemFromParams().
std::shared_ptr<const LqrGains> computeLqrGains(const ControllerContext& ctx, LqrCost cost,
                                                const ParamValues& params);

}  // namespace pushsim::control
