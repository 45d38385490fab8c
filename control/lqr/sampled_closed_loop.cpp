#include "control/lqr/sampled_closed_loop.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "control/actuator/torque_loop_response.hpp"

namespace pushsim::control {

namespace {

// [Phi, Gamma_d] of the zero-order-hold discretization, in one matrix exponential
void discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, Eigen::MatrixXd& Phi,
                Eigen::MatrixXd& Gamma) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt;
  M.topRightCorner(n, m) = B * dt;
  const Eigen::MatrixXd E = M.exp();
  Phi = E.topLeftCorner(n, n);
  Gamma = E.topRightCorner(n, m);
}

SampledLoopMode dominantMode(const Eigen::MatrixXd& M, double dt) {
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
  Eigen::Index i = 0;
  lambda.cwiseAbs().maxCoeff(&i);
  return {std::abs(lambda[i]), std::abs(std::arg(lambda[i])) / (2.0 * M_PI * dt)};
}

}  // namespace

SampledLoopMode sampledDominantMode(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& K, double dt) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  if (A.cols() != n || B.rows() != n || K.rows() != m || K.cols() != n) {
    throw std::invalid_argument("sampledDominantMode: expected A n x n, B n x m, K m x n");
  }
  if (!(dt > 0.0)) throw std::invalid_argument("sampledDominantMode: dt must be > 0");
  Eigen::MatrixXd Phi, Gamma;
  discretize(A, B, dt, Phi, Gamma);
  return dominantMode(Phi - Gamma * K, dt);
}

bool passesTrueJointState(const JointSensingDef& sensing) {
  return !sensing.filter_position && !sensing.filter_velocity &&
         sensing.velocity_source == VelocitySource::Measured;
}

namespace {

// the loop of sampledClosedLoopWithSensing(), with the torque loops' states appended when
// `loop` is hydraulic
Eigen::MatrixXd sampledClosedLoop(const Eigen::MatrixXd& A_m, const Eigen::MatrixXd& B_m,
                                  const Eigen::MatrixXd& K, const Eigen::MatrixXd& N, double dt,
                                  const JointSensingDef& sensing, const TorqueLoopDef* loop) {
  const Eigen::Index n = A_m.rows();
  const Eigen::Index nj = B_m.cols();
  const Eigen::Index nv = N.rows() / 2;
  if (A_m.cols() != n || B_m.rows() != n || N.cols() != n || N.rows() != 2 * nv || nv < nj ||
      K.rows() != nj || K.cols() != 2 * nv) {
    throw std::invalid_argument(
        "sampledClosedLoopWithSensing: expected A_m n x n, B_m n x nj, K nj x 2nv, N 2nv x n");
  }
  if (!(dt > 0.0)) throw std::invalid_argument("sampledClosedLoopWithSensing: dt must be > 0");
  validateJointSensingDef(sensing);
  const Eigen::Index base = nv - nj;  // the base's rows before the joints' in dq and in v
  const BiquadCoeffs pass{};          // y = x
  const BiquadCoeffs fp = sensing.filter_position ? designButterworthLowpass2(sensing.cutoff, sensing.rate) : pass;
  const BiquadCoeffs fv = sensing.filter_velocity ? designButterworthLowpass2(sensing.cutoff, sensing.rate) : pass;
  const bool finite_difference = sensing.velocity_source == VelocitySource::FiniteDifference;

  Eigen::MatrixXd Phi, Gamma;
  discretize(A_m, B_m, dt, Phi, Gamma);
  const Eigen::MatrixXd K_m = K * N;
  const auto K_p = K.middleCols(base, nj);
  const auto K_v = K.middleCols(nv + base, nj);

  // the torque loop of every joint over one tick, and where its state goes in z
  std::vector<TorqueLoopTickMap> maps;
  std::vector<Eigen::Index> loop_at;
  Eigen::Index n_loop = 0;
  if (loop != nullptr && loop->source == TorqueSource::Hydraulic) {
    if (loop->effort_limit.size() != nj) {
      throw std::invalid_argument("sampledClosedLoopThroughActuation: the torque loop has " +
                                  std::to_string(loop->effort_limit.size()) + " joints, B_m " +
                                  std::to_string(nj));
    }
    for (Eigen::Index j = 0; j < nj; ++j) {
      maps.push_back(torqueLoopTickMap(*loop, static_cast<int>(j), 1.0 / dt));
      loop_at.push_back(n + 5 * nj + n_loop);
      n_loop += maps.back().A.rows();
    }
  }

  // blocks of z = [x_m; s1_p; s2_p; p_prev; s1_v; s2_v; torque loops]
  const Eigen::Index nz = n + 5 * nj + n_loop;
  const Eigen::Index X = 0, S1P = n, S2P = n + nj, PP = n + 2 * nj, S1V = n + 3 * nj, S2V = n + 4 * nj;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(nj, nj);
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(nj, nz);   // true joint positions
  p.middleCols(X, n) = N.middleRows(base, nj);
  Eigen::MatrixXd pd = Eigen::MatrixXd::Zero(nj, nz);  // true joint rates
  pd.middleCols(X, n) = N.middleRows(nv + base, nj);
  Eigen::MatrixXd raw_v = pd;                          // the velocity signal before its filter
  if (finite_difference) {
    raw_v = sensing.rate * p;
    raw_v.middleCols(PP, nj) -= sensing.rate * I;
  }
  Eigen::MatrixXd p_hat = fp.b0 * p;  // y = b0 x + s1
  p_hat.middleCols(S1P, nj) += I;
  Eigen::MatrixXd pd_hat = fv.b0 * raw_v;
  pd_hat.middleCols(S1V, nj) += I;
  Eigen::MatrixXd u = K_p * (p - p_hat) + K_v * (pd - pd_hat);
  u.middleCols(X, n) -= K_m;

  // the torque applied over the tick: the command itself, or the loops' tick average
  Eigen::MatrixXd tau = u;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nz, nz);
  for (std::size_t j = 0; j < maps.size(); ++j) {
    const TorqueLoopTickMap& L = maps[j];
    const Eigen::Index s = loop_at[j], ns = L.A.rows();
    const Eigen::Index jj = static_cast<Eigen::Index>(j);
    tau.row(jj) = L.D_r * u.row(jj) + L.D_v * pd.row(jj) + L.D_m * pd_hat.row(jj);
    tau.block(jj, s, 1, ns) += L.C;
    M.middleRows(s, ns) = L.B_r * u.row(jj) + L.B_v * pd.row(jj) + L.B_m * pd_hat.row(jj);
    M.block(s, s, ns, ns) += L.A;
  }
  M.middleRows(X, n) = Gamma * tau;
  M.block(X, X, n, n) += Phi;
  // s1' = (b1 - a1 b0) x - a1 s1 + s2,  s2' = (b2 - a2 b0) x - a2 s1
  auto biquad = [&](const BiquadCoeffs& c, const Eigen::MatrixXd& x, Eigen::Index s1, Eigen::Index s2) {
    M.middleRows(s1, nj) = (c.b1 - c.a1 * c.b0) * x;
    M.block(s1, s1, nj, nj) += -c.a1 * I;
    M.block(s1, s2, nj, nj) += I;
    M.middleRows(s2, nj) = (c.b2 - c.a2 * c.b0) * x;
    M.block(s2, s1, nj, nj) += -c.a2 * I;
  };
  biquad(fp, p, S1P, S2P);
  M.middleRows(PP, nj) = p;
  biquad(fv, raw_v, S1V, S2V);
  return M;
}

}  // namespace

Eigen::MatrixXd sampledClosedLoopWithSensing(const Eigen::MatrixXd& A_m, const Eigen::MatrixXd& B_m,
                                             const Eigen::MatrixXd& K, const Eigen::MatrixXd& N,
                                             double dt, const JointSensingDef& sensing) {
  return sampledClosedLoop(A_m, B_m, K, N, dt, sensing, nullptr);
}

Eigen::MatrixXd sampledClosedLoopThroughActuation(const Eigen::MatrixXd& A_m,
                                                  const Eigen::MatrixXd& B_m,
                                                  const Eigen::MatrixXd& K,
                                                  const Eigen::MatrixXd& N, double dt,
                                                  const JointSensingDef& sensing,
                                                  const TorqueLoopDef& loop) {
  return sampledClosedLoop(A_m, B_m, K, N, dt, sensing, &loop);
}

SampledLoopMode sampledDominantModeThroughActuation(const Eigen::MatrixXd& A_m,
                                                    const Eigen::MatrixXd& B_m,
                                                    const Eigen::MatrixXd& K,
                                                    const Eigen::MatrixXd& N, double dt,
                                                    const JointSensingDef& sensing,
                                                    const TorqueLoopDef& loop) {
  return dominantMode(sampledClosedLoopThroughActuation(A_m, B_m, K, N, dt, sensing, loop), dt);
}

SampledLoopMode sampledDominantModeWithSensing(const Eigen::MatrixXd& A_m, const Eigen::MatrixXd& B_m,
                                              const Eigen::MatrixXd& K, const Eigen::MatrixXd& N,
                                              double dt, const JointSensingDef& sensing) {
  return dominantMode(sampledClosedLoopWithSensing(A_m, B_m, K, N, dt, sensing), dt);
}

}  // namespace pushsim::control
