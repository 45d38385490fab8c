#pragma once
// Choice of the hand contact among N_c candidates: the MIQP of thesis eqs. 5.19-5.20,
// solved exactly by enumeration.
//
// The MIQP: binaries b_i, sum_i b_i = 1; b_i = 0 forces contact i's forces to zero,
// b_i = 1 imposes its friction pyramid; minimize the force cost summed over the horizon
// steps k^ where dZ_k != 0, each force shifting the ZMP by dZ_k (eq. 5.12).
//
// Why enumeration is exact: exactly one b_i is 1, so the feasible set is the union over i
// of the sets "contact i active". With b = e_i fixed, the other contacts carry zero force
// and zero cost, and the remaining problem is contact i's QP over the steps. That QP
// separates over k, since no variable or constraint couples two steps, into one small
// convex problem per step (QP1, or a QP2 variant). Therefore
//   min MIQP = min_i sum_k min QP(i, k),
// and solving every per-contact problem exactly and taking the smallest total is the
// global optimum. Branch and bound would prove the same with more work. Costs are >= 0,
// so a candidate can be abandoned as soon as its partial sum reaches the best total so
// far (`prune`). That does not change the answer. Ties go to the lower index.
// Steps with dZ = 0 are skipped: the zero force is feasible there at zero cost for every
// candidate. Unreachable candidates (the reachability callback says no) have b_i = 0.
#include <span>

#include <Eigen/Core>

#include "control/hand/force_qp2.hpp"
#include "control/hand/force_qp2_exact.hpp"
#include "control/hand/function_ref.hpp"
#include "control/hand/hand_types.hpp"

namespace pushsim::control {

/// One step of the stage-1 MPC horizon that may need a hand force.
struct HorizonStep {
  ComState com;                                // planned CoM state at the step
  Eigen::Vector2d dZ = Eigen::Vector2d::Zero(); // required ZMP shift (stage-1 slack) [m]
  SlackBox slack;                              // S_z box for the QP2 models [m]
};

/// Which per-step force problem the selection uses.
enum class ForceModel {
  Qp1,           // exact shift dZ (thesis eqs. 5.19-5.20): closed form, see force_qp1.hpp
  Qp2Exact,      // shift dZ + S_z, exact convex form (force_qp2_exact.hpp)
  Qp2McCormick,  // shift dZ + S_z, McCormick relaxation (force_qp2.hpp)
};

struct ContactSelectionDef {
  ForceModel model = ForceModel::Qp1;
  bool prune = true;  // abandon a candidate once its partial cost reaches the best total
};

/// Result and scratch of selectContact(), sized once for a horizon length.
struct ContactSelection {
  HandStatus status = HandStatus::InvalidInput;
  int best = -1;          // chosen candidate, -1 if none (or none needed: n_steps == 0)
  double cost = 0.0;      // total cost of the best candidate over the steps [N^2]
  int n_steps = 0;        // steps with dZ != 0
  int n_unreachable = 0;  // candidates the callback rejected
  int n_infeasible = 0;   // reachable candidates with an infeasible step
  int n_pruned = 0;       // reachable candidates abandoned by the bound
  const char* invalid_field = nullptr;
  Eigen::Matrix3Xd f_W;        // column j: the best candidate's force at step step_of(j) [N]
  Eigen::VectorXi step_of;     // horizon index of column j (first n_steps entries)
  // scratch
  Eigen::Matrix3Xd f_scratch;
  Qp2Workspace qp2;
  Qp2ExactWorkspace qp2_exact;
};

/// @throws std::invalid_argument if max_steps < 1.
ContactSelection makeContactSelection(int max_steps);

/// Solves the MIQP of eqs. 5.19-5.20 exactly over `candidates` and `steps`.
/// `reachable(i)` is asked once per candidate i; false skips it.
/// Never throws or allocates. InvalidInput (naming the field) on bad data, or when
/// steps.size() exceeds the capacity of `out` ("steps"); Infeasible if no reachable
/// candidate has a feasible force at every step.
void selectContact(const HandDef& def, const ContactSelectionDef& selection_def,
                   std::span<const HorizonStep> steps,
                   std::span<const ContactCandidate> candidates,
                   FunctionRef<bool(int)> reachable, ContactSelection& out);

}  // namespace pushsim::control
