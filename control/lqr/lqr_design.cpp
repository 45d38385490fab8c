#include "control/lqr/lqr_design.hpp"

#include <cmath>
#include <stdexcept>

#include "control/lqr/sampled_closed_loop.hpp"
#include "control/model/data.hpp"

namespace pushsim::control {

const char* toString(LqrStatus status) {
  switch (status) {
    case LqrStatus::Ok: return "ok";
    case LqrStatus::InfeasiblePosture: return "infeasible_posture";
    case LqrStatus::SingularDynamics: return "singular_dynamics";
    case LqrStatus::CareFailed: return "care_failed";
    case LqrStatus::SampledUnstable: return "sampled_unstable";
  }
  return "unknown";
}

LqrGains designLqr(const Model& model, const LqrProblem& problem) {
  const int nv = model.nv;
  const int nj = model.nj;
  if (problem.q0.size() != model.nq) throw std::invalid_argument("designLqr: q0 must have nq entries");
  // entries <= 0 are not malformed input but an R that is not positive definite: the CARE
  // reports them as data
  if (problem.R.size() != nj || !problem.R.allFinite()) {
    throw std::invalid_argument("designLqr: R needs one finite entry per joint (" +
                                std::to_string(nj) + ")");
  }
  if (problem.load_share.size() != static_cast<Eigen::Index>(problem.contacts.size())) {
    throw std::invalid_argument("designLqr: one load share per contact");
  }
  LqrGains g;
  g.nv = nv;
  g.nj = nj;
  g.q0 = problem.q0;
  const ContactSet set = makeContactSet(model, problem.contacts);
  Data data(model);
  ContactData cdata(model, set);

  // tau0: the posture's gravity compensation with the requested weight distribution
  const GravityCompensationResult gc =
      gravityCompensation(model, data, set, cdata, problem.q0, problem.load_share, problem.gravity);
  g.tau0 = cdata.tau0;
  g.fc0 = cdata.fc0;
  if (!gc.feasible) {
    g.status = LqrStatus::InfeasiblePosture;
    g.message = "the contacts cannot hold the posture at rest (balance residual " +
                std::to_string(gc.residual) + ")";
    return g;
  }

  g.linearization = linearizeContactDynamics(model, set, problem.q0, g.tau0, problem.linearization);
  if (!g.linearization.ok) {
    g.status = LqrStatus::SingularDynamics;
    g.message = g.linearization.message;
    return g;
  }
  g.Q = problem.cost == LqrCost::Plain ? plainLqrCost(model, problem.plain)
                                       : momentumLqrCost(model, data, problem.q0, problem.momentum);
  for (const FrameLqrWeights& w : problem.frame_costs) addFrameLqrCost(model, data, problem.q0, w, g.Q);
  const Eigen::MatrixXd& N = g.linearization.N;
  g.Q_m = N.transpose() * g.Q * N;
  g.Q_m = 0.5 * (g.Q_m + g.Q_m.transpose());
  if (!(problem.R_acceleration >= 0.0) || !std::isfinite(problem.R_acceleration)) {
    throw std::invalid_argument("designLqr: R_acceleration must be finite and >= 0");
  }
  // R_jj + R_acc Phi_jj^2 (see lqr_design.hpp); Phi_jj = d qdd_j / d tau_j with the contacts
  Eigen::VectorXd r = problem.R;
  for (int j = 0; j < nj; ++j) {
    const double phi = g.linearization.PhiSt(nv - nj + j, j);
    r[j] += problem.R_acceleration * phi * phi;
  }
  g.R = r.asDiagonal();
  g.care = solveCare(g.linearization.A_m, g.linearization.B_m, g.Q_m, g.R, problem.care);
  if (g.care.status != CareStatus::Ok) {
    g.status = LqrStatus::CareFailed;
    g.message = std::string("CARE: ") + toString(g.care.status) + ": " + g.care.message;
    return g;
  }
  g.K = g.care.K * N.transpose();
  g.fastest_mode = g.care.closed_loop_eigenvalues.cwiseAbs().maxCoeff();
  if (problem.control_period > 0.0) {
    const bool through_sensing = !passesTrueJointState(problem.sensing);
    const bool through_loop =
        problem.torque_loop && problem.torque_loop->source == TorqueSource::Hydraulic;
    const SampledLoopMode mode =
        through_loop ? sampledDominantModeThroughActuation(g.linearization.A_m, g.linearization.B_m,
                                                           g.K, N, problem.control_period,
                                                           problem.sensing, *problem.torque_loop)
        : through_sensing
            ? sampledDominantModeWithSensing(g.linearization.A_m, g.linearization.B_m, g.K, N,
                                             problem.control_period, problem.sensing)
            : sampledDominantMode(g.linearization.A_m, g.linearization.B_m, g.care.K,
                                  problem.control_period);
    g.sampled_spectral_radius = mode.spectral_radius;
    g.sampled_dominant_frequency = mode.frequency;
    if (!(g.sampled_spectral_radius < 1.0)) {
      g.status = LqrStatus::SampledUnstable;
      g.message = "the closed loop is stable in continuous time but not sampled every " +
                  std::to_string(problem.control_period) + " s" +
                  (through_loop ? " through the torque loop" : "") +
                  (through_sensing ? (through_loop ? " and the joint sensing filters"
                                                   : " through the joint sensing filters")
                                   : "") +
                  " (spectral radius " + std::to_string(g.sampled_spectral_radius) +
                  " of a " + std::to_string(g.sampled_dominant_frequency) + " Hz mode; fastest mode " + std::to_string(g.fastest_mode) +
                  " rad/s): raise R_acc or R, or lower the velocity costs";
      return g;
    }
  }
  g.status = LqrStatus::Ok;
  return g;
}

}  // namespace pushsim::control
