#include "app/gui/decision_status.hpp"

#include <cmath>
#include <string_view>

#include "app/gui/number_format.hpp"
#include "control/hand/hand_phase.hpp"

namespace pushsim::app {
namespace {

// the value of a named signal, or none
std::optional<double> value(const control::Telemetry& t, std::string_view name) {
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    if (t.names[i] == name && static_cast<Eigen::Index>(i) < t.values.size()) {
      return t.values[static_cast<Eigen::Index>(i)];
    }
  }
  return std::nullopt;
}

int count(std::optional<double> v) { return v && std::isfinite(*v) ? static_cast<int>(std::lround(*v)) : 0; }

std::string millimetres(double m) { return formatQuantity(1e3 * m, "mm"); }

}  // namespace

std::optional<DecisionStatus> decisionStatus(const control::Telemetry& t) {
  if (!value(t, "mpc_status")) return std::nullopt;
  DecisionStatus d;
  d.mpc_slack = value(t, "mpc_slack").value_or(0.0);
  d.mpc_failures = count(value(t, "mpc_failures"));
  if (const auto swing = value(t, "step_timing")) {
    // the signal exists whenever the MPC plans; it is NaN while the timing is fixed or no step
    // is left to retime, and the counter says whether it ever was adapted
    d.next_swing = *swing;
    d.retimed_steps = count(value(t, "retimed_steps"));
    d.step_timing = std::isfinite(*swing) || d.retimed_steps > 0;
  }
  if (const auto phase = value(t, "hand_phase")) {
    d.hand = true;
    const int p = count(phase);
    d.hand_phase = p >= 0 && p <= 3 ? control::toString(static_cast<control::HandPhase>(p)) : "unknown";
    d.hand_contact = value(t, "hand_contact") ? count(value(t, "hand_contact")) : -1;
    d.hand_slack = value(t, "hand_slack").value_or(0.0);
    d.trunk_tip = value(t, "hand_tip_rate").value_or(0.0);
    d.slack_free = count(value(t, "hand_slack_free"));
    d.hand_force = value(t, "hand_force").value_or(0.0);
    d.hand_force_ref = value(t, "hand_force_ref").value_or(0.0);
    d.hand_contacts = count(value(t, "hand_contacts"));
  }
  return d;
}

std::string mpcDecisionText(const DecisionStatus& d) {
  std::string s = "MPC slack " + millimetres(d.mpc_slack);
  if (d.mpc_failures > 0) s += ", " + std::to_string(d.mpc_failures) + " failed solves";
  return s;
}

std::string timingDecisionText(const DecisionStatus& d) {
  if (!d.step_timing) return "";
  std::string s = std::isfinite(d.next_swing) ? "next swing " + formatQuantity(d.next_swing, "s") : "no step to retime";
  if (d.retimed_steps > 0) s += " (retimed " + std::to_string(d.retimed_steps) + "x)";
  return s;
}

std::string handDecisionText(const DecisionStatus& d) {
  if (!d.hand) return "";
  std::string s = "hand " + d.hand_phase;
  if (d.hand_contact >= 0) s += ", contact " + std::to_string(d.hand_contact);
  s += ": slack " + millimetres(d.hand_slack) + ", N_D " + std::to_string(d.slack_free) + ", trunk tip " +
       formatQuantity(d.trunk_tip, "1/s");
  if (d.hand_force > 0.5 || d.hand_force_ref > 0.5) {
    s += "; wall " + formatQuantity(d.hand_force, "N") + " of " + formatQuantity(d.hand_force_ref, "N") + " asked";
  }
  s += "; " + std::to_string(d.hand_contacts) + (d.hand_contacts == 1 ? " contact made" : " contacts made");
  return s;
}

}  // namespace pushsim::app
