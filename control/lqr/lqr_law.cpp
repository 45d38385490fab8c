#include "control/lqr/lqr_law.hpp"

#include <cassert>

#include "control/model/configuration.hpp"

namespace pushsim::control {

void lqrLaw(const Model& model, const Eigen::MatrixXd& K, const Eigen::VectorXd& tau0,
            const Eigen::VectorXd& q_ref, const Eigen::VectorXd& v_ref, const Eigen::VectorXd& q,
            const Eigen::VectorXd& v, LqrLawWorkspace& ws, Eigen::VectorXd& tau) {
  const int nv = model.nv;
  assert(K.rows() == model.nj && K.cols() == 2 * nv && tau0.size() == model.nj);
  assert(ws.x.size() == 2 * nv && tau.size() == model.nj);
  difference(model, q_ref, q, ws.x.head(nv));
  ws.x.tail(nv) = v - v_ref;
  tau = tau0;
  tau.noalias() -= K * ws.x;
}

}  // namespace pushsim::control
