#pragma once
// The continuous LQR gain runs on a sampled controller: the state is read every dt and the
// torque held in between (zero-order hold). A continuous closed loop with modes much faster
// than 1/dt (light wrist links with a velocity cost, say) is unstable when sampled, so the
// design checks the exact discretization of the reduced system:
//     [Phi, Gamma_d] = the first n rows of exp([A, B; 0, 0] dt),
//     x_{k+1} = (Phi - Gamma_d K) x_k,
// which is stable when its spectral radius is below 1.
#include <Eigen/Core>

namespace pushsim::control {

/// Spectral radius of Phi - Gamma_d K for x' = A x + B u, u = -K x held over dt [s].
/// @throws std::invalid_argument on inconsistent sizes or dt <= 0.
double sampledSpectralRadius(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& K, double dt);

}  // namespace pushsim::control
