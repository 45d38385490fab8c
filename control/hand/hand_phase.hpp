#pragma once
// When to reach for the wall, when the hand is on it, and when to let go: the decisions of
// thesis Alg. 1 around the MPC, as one plain step function per MPC period (docs/hand.md,
// "The hand's phases").
//
//   Idle --(the MPC's slack above slack_threshold, or the trunk tipping towards the wall, and a
//          candidate within reach)--> Reaching
//   Reaching --(the wall pushes on the hand with contact_force)--> Contact
//   Reaching --(no contact by reach time + reach_timeout, or the slack below the threshold
//              for release_after: the steps caught the push on the way)--> Releasing (gave up)
//   Contact --(slack below the threshold for release_after, the wall's force gone for
//             contact_lost_after, or the held point out of the arm's reach: the body walked
//             past it)--> Releasing
//   Releasing --(return_time)--> Idle
//
// The reach-time model is the thesis' N_D: the palm travels at reach_speed, so the first
// N_D = ceil(t_reach / T) samples of the MPC can have no slack (no hand force yet), where
// t_reach = max(reach_time_min, distance / reach_speed).
#include <Eigen/Core>
#include <span>

namespace pushsim::control {

enum class HandPhase { Idle, Reaching, Contact, Releasing };

const char* toString(HandPhase phase);

struct HandPhaseDef {
  double slack_threshold = 0.005;  // the MPC's largest slack that calls for a hand [m], > 0
  double reach_speed = 1.0;        // the palm's mean speed to the wall [m/s], > 0
  double reach_time_min = 0.2;     // no reach is quicker than this [s], >= 0
  double reach_timeout = 0.3;      // past the modelled reach time, give up [s], >= 0
  double contact_force = 5.0;      // the wall's force on the hand that means contact [N], > 0
  double release_after = 0.5;      // slack below the threshold this long lets go [s], >= 0
  double return_time = 0.6;        // the arm's way back before another reach [s], >= 0
  double contact_lost_after = 0.2;  // in contact, the wall's force below contact_force this
                                    // long means the hand came off: let go [s], >= 0
};

/// @throws std::invalid_argument naming the field (HandPhaseDef.reach_speed, ...).
void validateHandPhaseDef(const HandPhaseDef& def);

/// A candidate as the caller sees it this period.
struct HandCandidate {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // on the wall [m]
  int arm = -1;           // the arm that reaches it now (0 left, 1 right), -1: none
  double distance = 0.0;  // that palm's travel to it [m]
};

struct HandPhaseInput {
  double t = 0.0;                        // [s]
  double max_slack = 0.0;                // the MPC's max_i |S_i| this period [m]
  std::span<const HandCandidate> candidates;
  int preferred = -1;                    // a choice made outside (the contact selection of
                                         // eqs. 5.19-5.20); -1: the nearest within reach
  double hand_force = 0.0;               // the wall's normal force on the hand (reaching or in contact) [N]
  bool held_in_reach = true;             // in contact: the arm still reaches the held point
                                         // from the body's pose now (false: let go)
  bool tipping = false;                  // the trunk tips or leans towards the wall beyond the
                                         // caller's bounds: needs the hand as a slack above
                                         // slack_threshold does (docs/hand.md sec. 14)
};

struct HandPhaseState {
  HandPhase phase = HandPhase::Idle;
  int contact = -1;          // the candidate reached for / held, -1 when idle
  int arm = -1;
  double t_enter = 0.0;      // when the phase began [s]
  double t_reach = 0.0;      // the modelled reach time of the current reach [s]
  double t_calm = -1.0;      // since when the slack has been below the threshold (in
                             // contact), -1: it is not [s]
  double t_lost = -1.0;      // in contact, since when the wall's force has been below
                             // contact_force, -1: it is not [s]
};

/// What changed this period.
struct HandPhaseEvents {
  bool reach = false;    // a reach started (state.contact, state.arm say where)
  bool contact = false;  // the hand arrived
  bool gave_up = false;  // the reach timed out
  bool release = false;  // the hand lets go
  bool lost = false;     // ... because it came off the wall
  bool out_of_reach = false;  // ... because the arm no longer reaches the held point
  bool idle = false;     // the arm is back
};

/// One MPC period. @pre def validated; every preferred / candidate index in range.
HandPhaseEvents stepHandPhase(const HandPhaseDef& def, HandPhaseState& state, const HandPhaseInput& in);

/// t_reach = max(reach_time_min, distance / reach_speed) [s].
double handReachTime(const HandPhaseDef& def, double distance);

/// N_D of Alg. 1: the MPC samples (period T, horizon N) before the hand can push,
/// ceil(t_reach / T) clamped to [0, N]; 0 in contact.
int handSlackFreeSamples(const HandPhaseDef& def, const HandPhaseState& state, double distance, double period,
                         int samples);

}  // namespace pushsim::control
