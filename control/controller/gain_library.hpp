#pragma once
// A small library of LQR designs keyed by contact state and linearization pose (thesis sec.
// 4.3-4.4, CONTROL_NOTES §3): the gains change little with the pose along a gait and a lot
// with the contact state, so one design per contact state, optionally at a few poses, is
// enough. Selection is by the estimated contact state, then the nearest pose.
//
// A set on one foot is designed like the one-foot recovery's laws (one_foot_recovery.hpp):
// the swing sole's world pose and velocity get a cost (`swing_sole_weight`,
// `swing_sole_rate_weight`) so that the lifted foot follows its reference whatever the pelvis
// does, and the swing leg's R is multiplied by `swing_leg_R` so that the law does not use the
// swing leg as a reaction mass; its stance foot is guarded by the CoP clamp with
// `one_foot_cop_margin`. A set in double support is the balancing design at that pose, with
// the load shared between the feet as the pose's CoM puts it.
//
// Designing takes milliseconds per set, so a library is built when a controller is built, or
// on a tuner thread for live tuning, spread over the cores; the result is immutable and
// swapped in between ticks.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "control/controller/contact_wrench_guard.hpp"
#include "control/controller/controller.hpp"
#include "control/controller/cop_guard.hpp"
#include "control/controller/param_spec.hpp"
#include "control/lqr/lqr_design.hpp"
#include "control/walking/support_state.hpp"

namespace pushsim::control {

/// One linearization pose of the library.
struct GainPoseDef {
  SupportState support = SupportState::Double;
  Eigen::VectorXd q;        // the posture, nq; its supporting soles flat on the ground
  double left_share = 0.5;  // share of the weight on the left foot (double support only)
  std::string label;        // for reports: "double, CoM 35 % left"
};

struct GainSet {
  SupportState support = SupportState::Double;
  std::string label;
  ControllerContext ctx;  // the supports and the linearization posture (ctx.q_ref)
  std::shared_ptr<const LqrGains> gains;
  CopGuard cop_guard;
  ContactWrenchGuard wrench_guard;  // enabled in double support only (lqr_params.hpp)
};

struct GainLibrary {
  std::vector<GainSet> sets;
};

/// Designs one set. `params` are complete lqrParamSpecs(cost) values.
/// @throws std::invalid_argument when the design fails, naming the pose's label and the status.
GainSet designGainSet(const ControllerContext& ctx, LqrCost cost, const ParamValues& params,
                      const GainPoseDef& pose);

/// Designs every pose, on up to `threads` threads (0: the hardware's). Deterministic: the
/// result does not depend on the thread count.
/// @throws std::invalid_argument as designGainSet (the first failing pose in order).
std::shared_ptr<const GainLibrary> designGainLibrary(const ControllerContext& ctx, LqrCost cost,
                                                     const ParamValues& params,
                                                     const std::vector<GainPoseDef>& poses,
                                                     int threads = 0);

/// The set for `support` whose posture's joint angles are nearest to those of q (Euclidean
/// distance over the joints); -1 if the library has none for that support. No allocation.
int nearestGainSet(const GainLibrary& library, SupportState support, const Eigen::VectorXd& q);

/// Frobenius distance between the gain matrices of two sets (thesis Fig. 4.3).
double gainDistance(const GainSet& a, const GainSet& b);

}  // namespace pushsim::control
