#pragma once
// The whole gain design of the contact-consistent full-dynamics LQR (thesis ch. 3), as one
// pure function from a problem description to gains: gravity compensation tau0 of the
// posture, linearization and null-space reduction (contact_linearization.hpp), the state cost
// (lqr_cost.hpp), the CARE on the reduced system (care.hpp), and the map back
//     K = K_m N^T,     tau = tau0 - K x,     x = [q [-] q0; v]                   (3.20)
// It allocates and takes milliseconds, so it runs at start-up or on a GUI worker thread;
// the per-tick law is lqr_law.hpp.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"

#include "control/lqr/care.hpp"
#include "control/lqr/contact_linearization.hpp"
#include "control/lqr/lqr_cost.hpp"
#include "control/model/contact.hpp"
#include "control/model/gravity_compensation.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

enum class LqrCost { Plain, Momentum };

struct LqrProblem {
  Eigen::VectorXd q0;                  // posture to hold, size nq
  std::vector<ContactDef> contacts;    // supporting contacts (flat feet)
  Eigen::VectorXd load_share;          // share of the weight per contact, sums to 1
  LqrCost cost = LqrCost::Momentum;
  PlainLqrWeights plain;               // cost == Plain
  MomentumLqrWeights momentum;         // cost == Momentum
  std::vector<FrameLqrWeights> frame_costs;  // added to either cost (lqr_cost.hpp)
  Eigen::VectorXd R;                   // diagonal of R, nj [1/(N m)^2], > 0 to be valid
  // cost of the joint acceleration each torque causes on its own under the contacts:
  // R_jj += R_acceleration * (S Phi S^T)_jj^2 [1/(rad/s^2)^2], >= 0. It makes light distal
  // links (wrists, hip rotation) pay for their high mobility, which bounds the bandwidth of
  // their local loops so that the law also works sampled at control_period (see below).
  double R_acceleration = 0.0;
  double control_period = 0.0;         // dt of the sampled law [s]; > 0 checks the sampled
                                       // closed loop (sampled_closed_loop.hpp), 0 skips it
  // how the law reads the joints; the sampled check includes its filters and finite
  // differences unless it passes the true state
  JointSensingDef sensing = idealJointSensingDef();
  // the torque loop between the law and the joints; with a hydraulic one the sampled check
  // runs through it too (sampledClosedLoopThroughActuation); nullopt: an ideal torque source
  std::optional<TorqueLoopDef> torque_loop;
  ContactLinearizationDef linearization;
  GravityCompensationDef gravity;
  CareDef care;
};

enum class LqrStatus {
  Ok,
  InfeasiblePosture,    // the contacts cannot hold q0 at rest (gravity compensation)
  SingularDynamics,     // M or the contact matrix is singular (redundant contacts)
  CareFailed,           // see care.status and care.message
  SampledUnstable,      // stable in continuous time, but not when sampled at control_period
};

const char* toString(LqrStatus status);

/// Everything the design produced, for the law, the GUI and the reports.
struct LqrGains {
  LqrStatus status = LqrStatus::CareFailed;
  std::string message;         // empty when Ok
  int nv = 0;
  int nj = 0;
  Eigen::VectorXd q0;          // linearization posture, nq
  Eigen::VectorXd tau0;        // its gravity compensation [N m], nj
  Eigen::VectorXd fc0;         // the contact wrenches that go with it [N, N m]
  Eigen::MatrixXd Q;           // 2nv x 2nv full state cost
  Eigen::MatrixXd Q_m;         // reduced cost N^T Q N
  Eigen::MatrixXd R;           // nj x nj
  ContactLinearization linearization;  // A, B, N, A_m, B_m, ...
  CareResult care;             // S, K_m = care.K, residual, closed-loop eigenvalues
  Eigen::MatrixXd K;           // nj x 2nv full-state gain K_m N^T [N m/rad, N m s/rad, ...]
  double fastest_mode = 0.0;   // largest |eigenvalue| of the closed loop [rad/s]
  double sampled_spectral_radius = 0.0;  // of the sampled closed loop; 0 if not checked
  double sampled_dominant_frequency = 0.0;  // [Hz] of its largest mode (sampled_closed_loop.hpp)
};

/// Designs the gains. Never throws on numerical trouble (status says what failed).
/// @throws std::invalid_argument on malformed input: sizes, unknown contact frames, shares,
///   negative weights. An R that is not positive definite is a CareFailed status.
LqrGains designLqr(const Model& model, const LqrProblem& problem);

}  // namespace pushsim::control
