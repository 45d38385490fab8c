#pragma once
// Closed-loop frequency response of one joint's torque loop (the model of
// torque_loop.hpp), from the desired torque to the applied torque. This is the analytic
// counterpart of the sine tracking experiment of thesis Fig. 2.2.
//
// Where the test bench is: the joint drives a linear load J qdd + c qd + k q = tau,
// e.g. a limb hanging in the air, with gravity linearised into k. Alternatively the joint
// is locked (qd = 0), and then the piston disturbance and k_vc play no part.
//
// Why lifting: the loop is multi-rate, so it is not time-invariant at either rate alone.
// - The desired torque and the sensed velocity are sampled once per control tick of
//   T = 1 / sensing.rate.
// - The PID and the plant run N = inner_rate * T times per tick.
// - The load is advanced once per tick with the tick-average torque (physics at the
//   control rate, zero-order hold).
// Written over one whole tick, the loop is a time-invariant system at the control rate:
//   x[n+1] = A x[n] + B r[n],   tau_applied[n] = C x[n] + D r[n]
// - r[n] is the desired torque during tick n.
// - tau_applied[n] is the torque averaged over tick n.
// - A = Phys In^N Sense, where each factor is the linear map of one stage: the sensing at
//   the start of the tick, one inner step, and the load step.
// H(z) = C (zI - A)^-1 B + D is then exact at the sampled frequencies: a sine sampled at
// the control rate produces, in steady state, a sine scaled by H(e^{j 2 pi f T}). The
// tests compare this H with a simulation and, for a locked joint, with the scalar z-domain
// transfer function of the inner loop.
#include <complex>

#include <Eigen/Core>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"

namespace pushsim::control {

/// Linear load on the joint in the tracking experiment: J qdd + c qd + k q = tau.
struct JointLoad {
  bool locked = false;     // true: the joint cannot move (qd = 0), the rest is ignored
  double inertia = 0.25;   // J [kg m^2]
  double damping = 2.0;    // c [N m s/rad]
  double stiffness = 10.0; // k [N m/rad] (a hanging limb: m g l_com)
};

/// @throws std::invalid_argument naming the field unless J > 0, c >= 0, k >= 0 (finite).
void validateJointLoad(const JointLoad& load);

/// The loop of one joint written over one control tick (see the file comment).
struct LiftedTorqueLoop {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double D = 0.0;
  double period = 0.0;  // control tick T [s]
};

/// Builds the lifted model of joint `joint` of `loop` with the sensing (its rate sets the
/// control tick) and the load. Noise, saturation and constant offsets (b, beta) are left
/// out: they do not enter the small-signal response.
/// @throws std::invalid_argument if a def is invalid, `joint` is out of range, or
/// inner_rate / sensing.rate is not a whole number of steps.
LiftedTorqueLoop liftTorqueLoop(const TorqueLoopDef& loop, int joint,
                                const JointSensingDef& sensing, const JointLoad& load);

/// One joint's loop over one control tick as a linear map whose joint velocities come from
/// outside, for composing the loops of all joints with a multi-joint plant (the LQR design's
/// sampled check, sampled_closed_loop.hpp). With the loop's state s (torque, PID integral,
/// last torque, the delay line), the desired torque r, the true joint velocity qd and the
/// sensed one qd_meas held over the tick (as SimLoop hands them to stepTorqueLoop):
///     s' = A s + B_r r + B_v qd + B_m qd_meas
///     tau = C s + D_r r + D_v qd + D_m qd_meas     (the torque averaged over the tick)
/// The ideal source has no state and tau = r. Saturation and the constant offsets are left
/// out, as in liftTorqueLoop().
struct TorqueLoopTickMap {
  Eigen::MatrixXd A;
  Eigen::VectorXd B_r, B_v, B_m;
  Eigen::RowVectorXd C;
  double D_r = 1.0, D_v = 0.0, D_m = 0.0;
};

/// @throws std::invalid_argument as liftTorqueLoop() (control_rate in place of the sensing
/// rate).
TorqueLoopTickMap torqueLoopTickMap(const TorqueLoopDef& loop, int joint, double control_rate);

/// H(e^{j 2 pi f T}), the complex ratio of the applied to the desired torque at
/// `freq_hz` [Hz]. @throws std::invalid_argument unless 0 <= freq_hz < 1 / (2 T).
std::complex<double> torqueLoopResponse(const LiftedTorqueLoop& lifted, double freq_hz);

/// Spectral radius of A: below 1 means the loop is stable.
double spectralRadius(const LiftedTorqueLoop& lifted);

/// Torque bandwidth [Hz]: the lowest frequency at which |H| falls below 1/sqrt(2)
/// (-3 dB), located to 1e-6 Hz. It returns the Nyquist frequency 1 / (2T) if |H| stays
/// above that level.
double bandwidthHz(const LiftedTorqueLoop& lifted);

}  // namespace pushsim::control
