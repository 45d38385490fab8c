#pragma once
// The configuration space R^3 x SO(3) x R^nj of a floating-base Model (conventions in
// model.hpp): q = (p_WB, quat_WB (x, y, z, w), joint angles), v = (v_B, w_B, joint rates)
// with the base velocities in base axes.
//
//   integrate(q, v, dt):  p_WB + R_WB v_B dt,   quat_WB * exp(w_B dt),   q_j + v_j dt
//   difference(q0, q1):   R_WB0^T (p1 - p0),    log(quat0^-1 quat1),     q1_j - q0_j
//
// so difference(q0, integrate(q0, v, 1)) = v for |w_B| < pi, and
// integrate(q0, difference(q0, q1), 1) = q1 (up to the quaternion sign). The first-order
// tangent of integrate at dt = 0 is exactly the velocity v of the Jacobians.
// The output-argument versions never allocate; the value-returning ones allocate the result.
#include <Eigen/Core>

#include "control/model/model.hpp"

namespace pushsim::control {

/// q_out = the neutral configuration: base at the origin, identity orientation, zero angles.
/// @throws std::invalid_argument if q_out.size() != nq.
void neutral(const Model& model, Eigen::Ref<Eigen::VectorXd> q_out);
Eigen::VectorXd neutral(const Model& model);

/// Normalises the base quaternion of q in place.
/// @throws std::invalid_argument on a wrong size or a zero or non-finite quaternion.
void normalizeConfiguration(const Model& model, Eigen::Ref<Eigen::VectorXd> q);

/// q_out = q [+] v dt (see above). q_out may alias q.
/// @pre the quaternion of q has unit norm.
/// @throws std::invalid_argument on wrong sizes.
void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out);
Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v, double dt);

/// v_out = q1 [-] q0, the velocity that integrate() maps q0 to q1 with in unit time.
/// @pre both quaternions have unit norm.
/// @throws std::invalid_argument on wrong sizes.
void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);
Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1);

/// The base orientation of q as a unit quaternion (Eigen stores (x, y, z, w) like q[3:7]).
Eigen::Quaterniond baseQuaternion(const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace pushsim::control
