#pragma once
// The continuous LQR gain runs on a sampled controller: the state is read every dt and the
// torque held in between (zero-order hold). A continuous closed loop with modes much faster
// than 1/dt (light wrist links with a velocity cost, say) is unstable when sampled, so the
// design checks the exact discretization of the reduced system:
//     [Phi, Gamma_d] = the first n rows of exp([A, B; 0, 0] dt),
//     x_{k+1} = (Phi - Gamma_d K) x_k,
// which is stable when its spectral radius is below 1.
#include <Eigen/Core>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"

namespace pushsim::control {

/// The eigenvalue of largest modulus of a sampled closed loop.
struct SampledLoopMode {
  double spectral_radius = 0.0;  // its modulus; < 1: stable
  double frequency = 0.0;        // its frequency arg(lambda) / (2 pi dt), 0 for a real mode [Hz]
};

/// The dominant mode of Phi - Gamma_d K for x' = A x + B u, u = -K x held over dt [s].
/// @throws std::invalid_argument on inconsistent sizes or dt <= 0.
SampledLoopMode sampledDominantMode(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& K, double dt);

/// Whether `sensing` hands the controller the true joint state (no filter, measured
/// velocity), so that the plain check above applies.
bool passesTrueJointState(const JointSensingDef& sensing);

/// The same check with the joint sensing chain of the robot between the plant and the law
/// (joint_sensing.hpp; its linear part: noise left out). The base state is read exactly (ideal
/// estimator), the joints through finite differences and Butterworth filters, one sample per
/// control period. With the reduced system (A_m, B_m), its basis N (x = N x_m, full state
/// [dq; v], 2 nv rows, joints from row 6) and the full gain K the law applies (K_m = K N; only
/// K's values on the subspace enter the design, but the sensing errors are joint errors, off
/// the subspace, so the check takes the applied K):
///     p = joint rows of N x_m,  pd = joint-rate rows of N x_m
///     p_hat = H(p),  pd_hat = H(rate (p - p_prev))  (or H(pd) for a measured velocity)
///     u = -K_m x_m + K_p (p - p_hat) + K_v (pd - pd_hat)
/// with K_p, K_v the joint columns of K, and the filter and p_prev states appended to x_m:
/// z = [x_m; s1_p; s2_p; p_prev; s1_v; s2_v] (biquads in transposed direct form II).
/// Returns M of z_{k+1} = M z_k.
/// @throws std::invalid_argument on inconsistent sizes, dt <= 0 or an invalid sensing def.
Eigen::MatrixXd sampledClosedLoopWithSensing(const Eigen::MatrixXd& A_m, const Eigen::MatrixXd& B_m,
                                             const Eigen::MatrixXd& K, const Eigen::MatrixXd& N,
                                             double dt, const JointSensingDef& sensing);

/// The same loop with each joint's torque loop (torque_loop.hpp) between the law and the plant:
/// the law's torque is the desired torque r of the loop, the plant gets the loop's torque
/// averaged over the tick, and the loop reads the true joint rate (piston) and the sensed one
/// (k_vc), as SimLoop runs it (torqueLoopTickMap() in torque_loop_response.hpp; saturation
/// and constant offsets left out). z = [z of sampledClosedLoopWithSensing(); the loops' states,
/// joint by joint]. With an ideal torque source this is sampledClosedLoopWithSensing().
/// @throws std::invalid_argument as that, for a loop of another size, or a loop whose
///   inner rate is not a whole multiple of 1 / dt.
Eigen::MatrixXd sampledClosedLoopThroughActuation(const Eigen::MatrixXd& A_m,
                                                  const Eigen::MatrixXd& B_m,
                                                  const Eigen::MatrixXd& K,
                                                  const Eigen::MatrixXd& N, double dt,
                                                  const JointSensingDef& sensing,
                                                  const TorqueLoopDef& loop);

/// The dominant mode of sampledClosedLoopThroughActuation().
SampledLoopMode sampledDominantModeThroughActuation(const Eigen::MatrixXd& A_m,
                                                    const Eigen::MatrixXd& B_m,
                                                    const Eigen::MatrixXd& K,
                                                    const Eigen::MatrixXd& N, double dt,
                                                    const JointSensingDef& sensing,
                                                    const TorqueLoopDef& loop);

/// The dominant mode of sampledClosedLoopWithSensing().
SampledLoopMode sampledDominantModeWithSensing(const Eigen::MatrixXd& A_m, const Eigen::MatrixXd& B_m,
                                              const Eigen::MatrixXd& K, const Eigen::MatrixXd& N,
                                              double dt, const JointSensingDef& sensing);

}  // namespace pushsim::control
