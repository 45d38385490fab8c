#pragma once
// Joint torque loop between the controller's desired torque and the torque applied to the
// joint (thesis ch. 2, eqs. 2.1 and 2.2), vectorised over n joints.
//
// Why a plant model: the thesis' inner loop is a PID on the measured torque of a hydraulic
// actuator, so the PID needs something to act on. The model here is the linearised valve
// and piston of one joint, written in joint-torque units:
//
//   T_a dtau/dt = -tau + v(t) + beta - k_p qdot                              (plant)
//
// - tau [N m] is the actuator torque (the load-cell force through the linkage).
// - v [N m] is the valve command, scaled so that a held command v gives tau = v at rest.
//   It is the PID output u delayed by `delay_steps` inner steps (transport delay:
//   offboard communication for the old loop, one GDC card sample for the new one).
// - T_a [s] is the actuator bandwidth. Oil flow through the valve changes the chamber
//   pressure, while leakage across the valve and piston bleeds it off. Linearised, the
//   pressure (hence torque) follows the command as a first-order lag.
// - k_p qdot is the flow consumed by the moving piston. It lowers the pressure in
//   proportion to the joint velocity (k_p = hydraulic stiffness x T_a). This is the
//   disturbance that the velocity compensation k_vc qdot of eq. 2.1 cancels when
//   k_vc = k_p.
// - beta [N m] is the valve null offset: a centred spool does not give zero torque. The
//   bias b of eqs. 2.1 and 2.2 cancels it when b = -beta.
//
// The controller, once per inner step of length h = 1 / inner_rate:
//
//   e = tau_des - tau,  I += e h
//   u = k_ff tau_des + kp e + ki I - kd (tau - tau_prev) / h + k_vc qdot_meas + b
//
// - With k_vc = 0 this is eq. 2.2; with k_vc != 0 it is eq. 2.1.
// - The derivative acts on the measured torque, not on the error. The desired torque
//   changes in steps at every 1 kHz control tick, and differentiating those steps at
//   5 kHz would kick the valve.
// - u saturates at +-valve_limit_ratio x effort_limit.
// - The integral is frozen while the saturation is active in the direction of the error
//   (anti-windup).
//
// The plant is advanced exactly over each inner step, because v, tau_des and qdot are held
// constant during it. tau is clamped to +-effort_limit: the supply pressure limits the
// force. The desired torque is clamped to the same limits before the loop.
//
// The ideal torque source (TorqueSource::Ideal) skips all of this:
// applied = clamp(tau_des, -effort_limit, effort_limit).
#include <cstdint>

#include <Eigen/Core>

namespace pushsim::control {

enum class TorqueSource {
  Ideal,      // applied torque = saturated desired torque, no dynamics
  Hydraulic,  // inner PID at inner_rate acting on the first-order actuator model above
};

/// Per-joint gains of the inner loop, used to fill a TorqueLoopDef uniformly. The defaults
/// are the eq. 2.2 loop for the default HydraulicPlant (see torque_loop_presets.hpp).
struct TorqueLoopGains {
  double kp = 4.0;     // proportional gain on the torque error [-]
  double ki = 800.0;   // integral gain [1/s]
  double kd = 0.0;     // derivative gain, on the measured torque [s]
  double k_ff = 0.0;   // feed-forward of the desired torque [-] (0 in eqs. 2.1, 2.2)
  double k_vc = 0.0;   // velocity compensation k_vc of eq. 2.1, at the reference effort [N m s/rad]
  double bias = -2.0;  // bias b of eqs. 2.1, 2.2, at the reference effort [N m]
};

/// Parameters of the hydraulic actuator model, used to fill a TorqueLoopDef. piston_gain and
/// valve_offset are those of an actuator of reference_effort; makeTorqueLoopDef() scales
/// them to each joint's actuator, as if every actuator ran at the same supply pressure with
/// a piston sized to its effort limit e: torque per pressure grows with e, so the offset
/// (a pressure) scales with s = e / reference_effort and the piston's flow loss, a torque per
/// velocity, with s^2. Sized once for all joints, k_p = 15 N m s/rad against the inertia of a
/// hand (5e-4 kg m^2) put the wrists' oil-column mode at 280 Hz, which the 1 kHz coupling to
/// the physics made unstable (tests/control/actuator/humanoid_torque_loop_test.cpp).
struct HydraulicPlant {
  double time_constant = 0.005;    // T_a, first-order actuator bandwidth [s] (32 Hz)
  double piston_gain = 15.0;       // k_p, torque lost per unit joint velocity [N m s/rad]
  double valve_offset = 2.0;       // beta, torque produced by a centred valve [N m]
  double reference_effort = 150.0; // effort limit of the actuator the two above are for [N m]
};

/// Immutable description of the torque loop of n joints. Every vector has one entry per
/// joint, in the model's joint order.
struct TorqueLoopDef {
  TorqueSource source = TorqueSource::Hydraulic;
  double inner_rate = 5000.0;       // PID and plant update rate [Hz]
  int delay_steps = 1;              // transport delay from PID output to valve [inner steps]
  double valve_limit_ratio = 2.0;   // |u| <= ratio x effort_limit [-]
  Eigen::VectorXd effort_limit;     // torque limits, the URDF effort limits [N m], > 0
  Eigen::VectorXd kp;               // [-]
  Eigen::VectorXd ki;               // [1/s]
  Eigen::VectorXd kd;               // [s]
  Eigen::VectorXd k_ff;             // [-]
  Eigen::VectorXd k_vc;             // [N m s/rad]
  Eigen::VectorXd bias;             // [N m]
  Eigen::VectorXd time_constant;    // T_a [s], >= 0 (0: the valve sets the torque at once)
  Eigen::VectorXd piston_gain;      // k_p [N m s/rad]
  Eigen::VectorXd valve_offset;     // beta [N m]
};

/// A def for effort_limit.size() joints with the same PID gains on every joint; the plant's
/// piston gain and valve offset, and with them k_vc and the bias that compensate them, are
/// scaled to each joint's effort limit (see HydraulicPlant). The scalar settings keep their
/// defaults (hydraulic, 5 kHz, 1 step of delay).
/// @throws std::invalid_argument unless plant.reference_effort > 0.
TorqueLoopDef makeTorqueLoopDef(const Eigen::VectorXd& effort_limit,
                                const TorqueLoopGains& gains = {},
                                const HydraulicPlant& plant = {});

/// Checks sizes, signs and finiteness of every field.
/// @throws std::invalid_argument naming the offending field (e.g. "TorqueLoopDef.kp[3]").
void validateTorqueLoopDef(const TorqueLoopDef& def);

/// Mutable state of the loop of n joints. Built by makeTorqueLoopState from one def and
/// only valid with that def (it caches coefficients derived from it).
struct TorqueLoopState {
  Eigen::VectorXd tau_applied;  // time average of the applied torque over the last step
                                // [N m]; hold this over the physics step just advanced
  Eigen::VectorXd tau;          // actuator torque at the end of the last step [N m]
  Eigen::VectorXd integral;     // integral of the torque error [N m s]
  Eigen::VectorXd tau_prev;     // actuator torque one inner step earlier [N m]
  Eigen::MatrixXd delay_line;   // n x delay_steps ring buffer of PID outputs [N m]
  int delay_head = 0;           // column of the oldest entry of delay_line
  double time_carry = 0.0;      // advanced time not yet covered by an inner step [s]
  std::int64_t inner_steps = 0; // inner steps run since construction
  std::int64_t nonfinite_inputs = 0;  // non-finite desired torques seen (replaced by 0)
  // cached from the def and scratch; no allocation happens in stepTorqueLoop
  Eigen::VectorXd decay;        // exp(-h / T_a) per joint [-]
  Eigen::VectorXd hold_weight;  // integral over one inner step of the target's share [s]
  Eigen::VectorXd tau_des_sat;  // saturated desired torque [N m]
  Eigen::VectorXd tau_sum;      // integral of the applied torque over the step [N m s]
};

/// Validates `def` and returns a zero state (zero torque, empty delay line).
/// @throws std::invalid_argument as validateTorqueLoopDef.
TorqueLoopState makeTorqueLoopState(const TorqueLoopDef& def);

/// Puts every joint at the steady state that holds `tau0` [N m] at rest (zero velocity):
/// the actuator torque, the delay line and the integral are set consistently, so that a
/// simulation can start from the gravity-compensating torque without a transient.
/// @pre state made from def. @throws std::invalid_argument if tau0 has the wrong size.
void resetTorqueLoop(const TorqueLoopDef& def, TorqueLoopState& state,
                     const Eigen::Ref<const Eigen::VectorXd>& tau0);

/// Advances the loop by `duration` [s]. It runs as many inner steps of length
/// 1 / inner_rate as fit in the time advanced so far (a remainder carries over). The inputs
/// are held constant for the whole duration (zero-order hold from the control tick).
/// - tau_des [N m]: the desired torque from the controller.
/// - qdot [rad/s]: the true joint velocity, which drives the piston disturbance.
/// - qdot_meas [rad/s]: the sensed velocity, which the compensation k_vc uses.
/// The result is in state.tau_applied (average over the duration) and state.tau (at its
/// end). A non-finite desired torque is replaced by 0 and counted in
/// state.nonfinite_inputs. Allocation-free.
/// @pre state made from def.
/// @throws std::invalid_argument if a vector has the wrong size or duration is not > 0.
void stepTorqueLoop(const TorqueLoopDef& def, TorqueLoopState& state,
                    const Eigen::Ref<const Eigen::VectorXd>& tau_des,
                    const Eigen::Ref<const Eigen::VectorXd>& qdot,
                    const Eigen::Ref<const Eigen::VectorXd>& qdot_meas, double duration);

}  // namespace pushsim::control
