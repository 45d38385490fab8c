#include "control/hand/contact_selection.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "control/hand/force_qp1.hpp"

namespace pushsim::control {

namespace {

// one step's force problem for one candidate (inputs already checked)
HandForce solveStep(const HandDef& def, ForceModel model, const HorizonStep& step,
                    const ContactCandidate& contact, ContactSelection& out) {
  switch (model) {
    case ForceModel::Qp1:
      return solveQp1Scalar(qp1Scalar(def, step.com, step.dZ, contact),
                            1e-9 * (1.0 + contact.fn_max));
    case ForceModel::Qp2Exact:
      return solveQp2Exact(def, step.com, step.dZ, step.slack, contact, out.qp2_exact);
    case ForceModel::Qp2McCormick:
      return solveQp2McCormick(def, step.com, step.dZ, step.slack, contact, out.qp2).force;
  }
  return HandForce{};
}

void invalid(ContactSelection& out, const char* field) {
  out.status = HandStatus::InvalidInput;
  out.invalid_field = field;
  out.best = -1;
  out.cost = 0.0;
}

}  // namespace

ContactSelection makeContactSelection(int max_steps) {
  if (max_steps < 1) {
    throw std::invalid_argument("makeContactSelection: max_steps must be >= 1, got " +
                                std::to_string(max_steps));
  }
  ContactSelection s;
  s.f_W = Eigen::Matrix3Xd::Zero(3, max_steps);
  s.f_scratch = Eigen::Matrix3Xd::Zero(3, max_steps);
  s.step_of = Eigen::VectorXi::Constant(max_steps, -1);
  s.qp2 = makeQp2Workspace();
  s.qp2_exact = makeQp2ExactWorkspace();
  return s;
}

void selectContact(const HandDef& def, const ContactSelectionDef& selection_def,
                   std::span<const HorizonStep> steps,
                   std::span<const ContactCandidate> candidates,
                   FunctionRef<bool(int)> reachable, ContactSelection& out) {
  out.invalid_field = nullptr;
  out.best = -1;
  out.cost = 0.0;
  out.n_steps = 0;
  out.n_unreachable = 0;
  out.n_infeasible = 0;
  out.n_pruned = 0;
  if (static_cast<Eigen::Index>(steps.size()) > out.f_W.cols()) return invalid(out, "steps");
  if (const char* f = checkHandDef(def)) return invalid(out, f);
  const bool needs_slack = selection_def.model != ForceModel::Qp1;

  // the k^ of eq. 5.19: steps that ask for a shift
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const HorizonStep& st = steps[k];
    if (const char* f = checkComState(st.com)) return invalid(out, f);
    if (!st.dZ.allFinite()) return invalid(out, "HorizonStep.dZ");
    if (needs_slack && checkSlackBox(st.slack)) return invalid(out, "HorizonStep.slack");
    if (st.dZ.x() != 0.0 || st.dZ.y() != 0.0) out.step_of(out.n_steps++) = static_cast<int>(k);
  }
  if (out.n_steps == 0) {
    out.status = HandStatus::Optimal;  // nothing to shift: no contact needed
    return;
  }

  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const int index = static_cast<int>(i);
    if (!reachable(index)) {
      ++out.n_unreachable;
      continue;
    }
    const ContactCandidate& contact = candidates[i];
    if (const char* f = checkContact(contact)) return invalid(out, f);
    double total = 0.0;
    bool feasible = true;
    bool pruned = false;
    for (int j = 0; j < out.n_steps; ++j) {
      const HorizonStep& st = steps[static_cast<std::size_t>(out.step_of(j))];
      const HandForce f = solveStep(def, selection_def.model, st, contact, out);
      if (f.status == HandStatus::Infeasible) {
        feasible = false;
        break;
      }
      if (f.status != HandStatus::Optimal) {
        out.status = f.status;
        out.invalid_field = f.invalid_field;
        out.best = -1;
        return;
      }
      total += f.cost;
      out.f_scratch.col(j) = f.f_W;
      if (selection_def.prune && total >= best_cost) {
        pruned = true;
        break;
      }
    }
    if (!feasible) {
      ++out.n_infeasible;
    } else if (pruned) {
      ++out.n_pruned;
    } else if (total < best_cost) {
      best_cost = total;
      out.best = index;
      out.f_W.swap(out.f_scratch);  // pointer swap: the best forces stay in f_W
    }
  }
  if (out.best < 0) {
    out.status = HandStatus::Infeasible;
    return;
  }
  out.status = HandStatus::Optimal;
  out.cost = best_cost;
}

}  // namespace pushsim::control
