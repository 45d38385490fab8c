#pragma once
// What the walking controller has just decided, for the GUI to show live (thesis Alg. 1): the
// MPC's slack, the next step's timing, and the hand's phase, contact and forces. Read from the
// controller's telemetry by name, so that it follows whatever the controller publishes and
// needs no access to its internals; no ImGui.
#include <optional>
#include <string>

#include "control/controller/controller.hpp"

namespace pushsim::app {

struct DecisionStatus {
  double mpc_slack = 0.0;      // the largest slack of the last MPC solve [m]
  int mpc_failures = 0;        // solves that did not end optimal
  bool step_timing = false;    // mpc_step_timing adapt is on
  double next_swing = 0.0;     // the next step's single support [s]; NaN: no step to retime
  int retimed_steps = 0;
  bool hand = false;           // hand_contact on
  std::string hand_phase;      // "idle", "reaching", "contact", "releasing"
  int hand_contact = -1;       // the candidate reached for, -1 none
  double hand_slack = 0.0;     // the slack of the solve the hand reads [m]
  double trunk_tip = 0.0;      // the trunk's tip towards the wall, hand_tip_rate's measure [1/s]
  int slack_free = 0;          // N_D of that solve
  double hand_force = 0.0;     // the wall's force on the hand [N]
  double hand_force_ref = 0.0; // the force asked of the wall [N]
  int hand_contacts = 0;       // contacts made
};

/// The decisions of a controller with a footstep MPC (telemetry `mpc_status`); none otherwise.
std::optional<DecisionStatus> decisionStatus(const control::Telemetry& telemetry);

/// One line each: "MPC slack 12.0 mm", "next swing 0.50 s (retimed 2x)", "hand reaching for
/// contact 3: slack 12.0 mm, N_D 2; wall 35 N of 40 N asked; 1 contact made". Empty lines left out.
std::string mpcDecisionText(const DecisionStatus& d);
std::string timingDecisionText(const DecisionStatus& d);
std::string handDecisionText(const DecisionStatus& d);

}  // namespace pushsim::app
