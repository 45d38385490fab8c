#pragma once
// The largest impulse a controller recovers from without stepping, by bisection of whole
// simulations: `pushsim maxpush` and the max-impulse cases of `pushsim sweep` call it.
//
// Every trial is a whole simulation of the scenario through SimLoop, with its pushes
// replaced by one constant push of the given duration on the torso. A trial is recovered
// when the robot did not fall and its CoM is back within `com_tolerance` of its start
// `settle` seconds after the push ended. The largest recoverable impulse is bracketed by
// parallel bisection: each round runs one trial per thread at evenly spaced impulses inside
// the bracket [largest recovered, smallest failed], so a round shrinks it threads + 1 times.
//
// The comparison bound is the capture point of the linear inverted pendulum (LIPM): an
// impulse J gives the CoM the velocity J / mass, and it can still be stopped over the
// support polygon while the capture point c + v / omega stays inside it:
//     J_max = mass * omega * d,   omega = sqrt(g / z_c),
// d the distance from the CoM's ground projection to the polygon edge along the push,
// z_c the CoM height, the polygon the convex hull of the supporting soles.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/scenario/scenario_def.hpp"

namespace pushsim::app {

struct MaxPushDef {
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitX();  // unit push direction
  double duration = 0.1;        // push duration [s]
  double start = 1.0;           // push start [s]
  double settle = 3.0;          // simulated time after the push [s]
  double com_tolerance = 0.02;  // recovered: CoM back within this of its start [m]
  std::string link;             // pushed link; empty: the robot's trunk (robot.yaml `trunk`)
  Eigen::Vector3d point_L = Eigen::Vector3d(0.0, 0.0, 0.2);  // application point [m]
  double max_impulse = 60.0;    // upper end of the search [N s]
  double tolerance = 0.25;      // stop when the bracket is this narrow [N s]
  int threads = 0;              // 0: all cores
  int scan = 0;                 // impulses of the first round, evenly up to max_impulse (0: one
                                // per thread). The bracket is the smallest failure and the
                                // largest success below it; near a controller's limit the outcome
                                // need not be monotonic, and a coarse first round can step over
                                // a failure below a lucky success: scan finer to rule that out
  std::string controller;       // empty: the scenario's; else this type (params carried over by key)
  // SIGINT/SIGTERM/SIGHUP (interrupt.hpp) stop the search: the trials in flight stop at their
  // next tick and are dropped, no new one starts, and the result says so (the maxpush command)
  bool stop_on_interrupt = false;
};

struct PushTrial {
  double impulse = 0.0;     // [N s]
  bool recovered = false;
  bool fell = false;
  double fall_time = 0.0;   // [s]
  double final_com_deviation = 0.0;  // [m]
  double max_com_deviation = 0.0;    // [m]
  bool interrupted = false; // stopped by a signal: no outcome (dropped from MaxPushResult::trials)
};

struct MaxPushResult {
  double recovered = 0.0;   // largest impulse recovered [N s] (0 if none was)
  double failed = 0.0;      // smallest impulse failed above it [N s]; max_impulse if none
  bool bracketed = false;   // a failure was found below max_impulse
  double capture_point_bound = 0.0;  // m omega d [N s]
  double support_distance = 0.0;     // d [m]
  std::vector<PushTrial> trials;     // every trial, in the order run
  int interrupt_signal = 0;  // stop_on_interrupt: the signal that stopped the search; the
                             // bracket is then that of the trials finished, not final
};

/// The scenario of one trial: pushes replaced, duration, no logs, stop right after a fall.
/// @throws std::invalid_argument if the link is unknown or the controller type is.
engine::Scenario pushTrialScenario(const engine::Scenario& base, const MaxPushDef& def,
                                   double impulse);

/// Runs one trial (a whole simulation).
PushTrial runPushTrial(const engine::Scenario& base, const MaxPushDef& def, double impulse);

/// The LIPM capture-point bound and the distance d (see above) for the scenario's posture
/// and supporting soles (the feet's collision boxes), along def.direction_W.
void capturePointBound(const engine::Scenario& scenario, const Eigen::Vector3d& direction_W,
                       double& bound, double& distance);

/// Brackets the largest recoverable impulse.
MaxPushResult findMaxPush(const engine::Scenario& scenario, const MaxPushDef& def);

}  // namespace pushsim::app
