#pragma once
// Rigid-body dynamics of the floating-base tree (thesis eq. 3.1):
//     M(q) qdd + h(q, v) = S^T tau + (external forces),   h = C(q, v) v + g(q),
// with S = [0_{nj x 6}, I_nj] (joints after the base; the thesis orders them the other way).
// Generalized forces have the layout of v: base rows are the wrench on the base in base axes
// about the base origin (force; moment), then joint torques.
//
// Each function computes the kinematics it needs, so it can be called on its own;
// computeAllTerms() shares one kinematics pass among all the terms.
#include <Eigen/Core>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

/// Mass matrix data.M by the composite rigid body algorithm (also data.Ic_W, data.F_W).
/// @throws std::invalid_argument on wrong sizes.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Inverse dynamics data.tau = M(q) a + h(q, v) by recursive Newton-Euler, size nv.
/// @throws std::invalid_argument on wrong sizes.
const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a);

/// Bias forces data.h = C(q, v) v + g(q).
const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& v);

/// Generalized gravity data.g = h(q, 0).
const Eigen::VectorXd& computeGeneralizedGravity(const Model& model, Data& data,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q);

/// One pass for everything a controller tick needs: forwardKinematics(q, v), M, h, g, and the
/// momentum terms (data.p_WCom, v_WCom, J_Com, A_G, h_G, dA_G_v; see momentum.hpp).
/// Frame Jacobians and Jdot v can be read afterwards (kinematics.hpp).
void computeAllTerms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v);

/// A Coriolis matrix data.C with C v = h - g and Mdot - 2C skew-symmetric
/// (C = sum_b J_b^T (I_b Jdot_b + (V_b x*) I_b J_b) over the bodies b; world-frame form).
/// Also runs computeAllTerms.
const Eigen::MatrixXd& computeCoriolisMatrix(const Model& model, Data& data,
                                             const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& v);

/// Forward dynamics without contacts: data.qdd = M^-1 (S^T tau - h), through the sparse
/// factorization of mass_factorization.hpp. tau: joint torques [N m], size nj.
/// @return false if M was not positive definite (data.qdd is then not valid).
/// @throws std::invalid_argument on wrong sizes.
bool forwardDynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& tau);

/// As forwardDynamics, with a full generalized force f (size nv, layout of v) instead of
/// S^T tau: data.qdd = M^-1 (f - h). The inverse of rnea().
bool forwardDynamicsGeneralized(const Model& model, Data& data,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& v,
                                const Eigen::Ref<const Eigen::VectorXd>& f);

}  // namespace pushsim::control
