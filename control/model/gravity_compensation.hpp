#pragma once
// Gravity compensation for a posture held by a set of contacts: the joint torques tau0 and
// contact forces fc0 with which the robot stays at rest, qdd = 0 at v = 0, while each contact
// carries a chosen share of the weight (double-support weight shifting, thesis ch. 4).
//
// At rest eq. 3.1 reads g(q) = S^T tau0 + Jc^T fc0. Its 6 base rows do not contain tau0:
//     Jc_base^T fc0 = g_base                                   (static balance of the robot)
// and the joint rows then give the torques:
//     tau0 = g_joints - Jc_joints^T fc0.
// The balance leaves fc0 under-determined (internal forces between the contacts); we add the
// requested loads, u . f_i = share_i * mass * |g| with u = -g / |g| (one of them is implied
// by the balance and dropped), and take the fc0 minimising
//     sum_i ( |f_i|^2 + |n_i|^2 / L^2 ) / (share_i mass |g|)^2
// over the contacts with share_i > 0 (contacts with share 0 carry nothing). For a flat foot
// n_i / (u . f_i) is the offset of its centre of pressure from the foot frame origin, so the
// objective keeps every CoP as close to its frame origin as the balance allows, measured
// against the length L, and the tangential forces (friction) small relative to the load.
// This is the minimum-norm solution fc0 = W^-1 A^T (A W^-1 A^T)^-1 b of A fc0 = b.
// Derivation and checks: docs/dynamics.md.
#include <Eigen/Core>

#include "control/model/contact.hpp"
#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

struct GravityCompensationDef {
  double cop_length = 0.05;  // L: CoP offset that costs as much as a tangential force equal
                             // to the load [m]; > 0
  double tolerance = 1e-9;   // largest balance residual, relative to mass * |g|, accepted
};

struct GravityCompensationResult {
  bool feasible = false;  // the contacts can hold the posture with the requested loads
  double residual = 0.0;  // largest violation of the balance and load rows [N or N m]
};

/// Computes cdata.tau0 (nj) and cdata.fc0 (m, layout of contact.hpp) for configuration q.
/// load_share: one entry per contact, >= 0, summing to 1.
/// Also fills data.g, cdata.Jc and the kinematics of q.
/// @return feasible = false if no contact forces satisfy the balance with those loads (e.g. a
///   single point contact away from the CoM's vertical); tau0, fc0 then are the least-squares
///   attempt and must not be used.
/// @throws std::invalid_argument on wrong sizes, negative shares, shares not summing to 1,
///   or cop_length <= 0.
GravityCompensationResult gravityCompensation(const Model& model, Data& data, const ContactSet& set,
                                              ContactData& cdata,
                                              const Eigen::Ref<const Eigen::VectorXd>& q,
                                              const Eigen::Ref<const Eigen::VectorXd>& load_share,
                                              const GravityCompensationDef& def = {});

}  // namespace pushsim::control
