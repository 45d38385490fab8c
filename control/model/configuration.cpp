#include "control/model/configuration.hpp"

#include <cmath>
#include <stdexcept>

#include "control/model/checks.hpp"
#include "control/model/so3.hpp"

namespace pushsim::control {

using detail::checkSize;

Eigen::Quaterniond baseQuaternion(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return Eigen::Quaterniond(q[6], q[3], q[4], q[5]);
}

void neutral(const Model& model, Eigen::Ref<Eigen::VectorXd> q_out) {
  checkSize("neutral", "q_out", q_out.size(), model.nq);
  q_out.setZero();
  q_out[6] = 1.0;
}

Eigen::VectorXd neutral(const Model& model) {
  Eigen::VectorXd q(model.nq);
  neutral(model, q);
  return q;
}

void normalizeConfiguration(const Model& model, Eigen::Ref<Eigen::VectorXd> q) {
  checkSize("normalizeConfiguration", "q", q.size(), model.nq);
  const double norm = q.segment<4>(3).norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("normalizeConfiguration: base quaternion is zero or not finite");
  }
  q.segment<4>(3) /= norm;
}

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out) {
  checkSize("integrate", "q", q.size(), model.nq);
  checkSize("integrate", "v", v.size(), model.nv);
  checkSize("integrate", "q_out", q_out.size(), model.nq);
  // read the whole base first so that q_out may alias q
  const Eigen::Quaterniond quat0 = baseQuaternion(q);
  const Eigen::Vector3d p0 = q.head<3>();
  const Eigen::Vector3d dp = quat0 * (v.head<3>() * dt);
  Eigen::Quaterniond quat1 = quat0 * quatExp(v.segment<3>(3) * dt);
  // keep the norm at one to round-off over long integrations
  quat1.normalize();
  q_out.head<3>() = p0 + dp;
  q_out.segment<4>(3) = quat1.coeffs();
  q_out.tail(model.nj) = q.tail(model.nj) + dt * v.tail(model.nj);
}

Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v, double dt) {
  Eigen::VectorXd out(model.nq);
  integrate(model, q, v, dt, out);
  return out;
}

void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out) {
  checkSize("difference", "q0", q0.size(), model.nq);
  checkSize("difference", "q1", q1.size(), model.nq);
  checkSize("difference", "v_out", v_out.size(), model.nv);
  const Eigen::Quaterniond quat0 = baseQuaternion(q0);
  const Eigen::Quaterniond quat1 = baseQuaternion(q1);
  v_out.head<3>() = quat0.conjugate() * (q1.head<3>() - q0.head<3>());
  v_out.segment<3>(3) = quatLog(quat0.conjugate() * quat1);
  v_out.tail(model.nj) = q1.tail(model.nj) - q0.tail(model.nj);
}

Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1) {
  Eigen::VectorXd out(model.nv);
  difference(model, q0, q1, out);
  return out;
}

}  // namespace pushsim::control
