#include "control/lqr/contact_linearization.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <stdexcept>

#include "control/model/configuration.hpp"
#include "control/model/data.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"

namespace pushsim::control {

ContactLinearization linearizeContactDynamics(const Model& model, const ContactSet& contacts,
                                              const Eigen::VectorXd& q0,
                                              const Eigen::VectorXd& tau0,
                                              const ContactLinearizationDef& def) {
  if (q0.size() != model.nq || tau0.size() != model.nj) {
    throw std::invalid_argument("linearizeContactDynamics: q0 must have nq and tau0 nj entries");
  }
  if (!(def.fd_step > 0.0)) {
    throw std::invalid_argument("linearizeContactDynamics: fd_step must be > 0");
  }
  const int nv = model.nv;
  const int nj = model.nj;
  ContactLinearization out;
  out.nv = nv;
  out.nj = nj;
  out.m = contacts.rows;
  Data data(model);
  ContactData cdata(model, contacts);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(nv);

  // Gamma by central differences on the tangent space (3.16-3.18)
  out.Gamma.resize(nv, nv);
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd q(model.nq), f_plus(nv);
  const double h = def.fd_step;
  for (int i = 0; i < nv; ++i) {
    dq[i] = h;
    integrate(model, q0, dq, 1.0, q);
    bool good = contactDynamics(model, data, contacts, cdata, q, v0, tau0);
    f_plus = cdata.qdd;
    dq[i] = -h;
    integrate(model, q0, dq, 1.0, q);
    good = contactDynamics(model, data, contacts, cdata, q, v0, tau0) && good;
    dq[i] = 0.0;
    if (!good) {
      out.message = "the contact dynamics are singular near q0 (redundant contacts?)";
      return out;
    }
    out.Gamma.col(i) = (f_plus - cdata.qdd) / (2.0 * h);
  }

  // Phi S^T = (M^-1 - M^-1 Jc^T (Jc M^-1 Jc^T)^-1 Jc M^-1) S^T at q0 (3.6)
  if (!contactDynamics(model, data, contacts, cdata, q0, v0, tau0)) {
    out.message = "the contact dynamics are singular at q0 (redundant contacts?)";
    return out;
  }
  out.qdd0 = cdata.qdd;
  out.Jc = cdata.Jc;
  const Eigen::LLT<Eigen::MatrixXd> m_llt(data.M);
  if (m_llt.info() != Eigen::Success) {
    out.message = "the mass matrix is not positive definite at q0";
    return out;
  }
  Eigen::MatrixXd St = Eigen::MatrixXd::Zero(nv, nj);
  St.bottomRows(nj).setIdentity();
  const Eigen::MatrixXd MinvSt = m_llt.solve(St);
  const int m = contacts.rows;
  if (m > 0) {
    const Eigen::MatrixXd MinvJt = m_llt.solve(out.Jc.transpose());
    const Eigen::LLT<Eigen::MatrixXd> g_llt(out.Jc * MinvJt);
    if (g_llt.info() != Eigen::Success) {
      out.message = "Jc M^-1 Jc^T is singular at q0 (redundant contacts?)";
      return out;
    }
    out.PhiSt = MinvSt - MinvJt * g_llt.solve(out.Jc * MinvSt);
  } else {
    out.PhiSt = MinvSt;
  }

  // state space (3.14-3.15), Lambda = 0 at v = 0
  out.A = Eigen::MatrixXd::Zero(2 * nv, 2 * nv);
  out.A.topRightCorner(nv, nv).setIdentity();
  out.A.bottomLeftCorner(nv, nv) = out.Gamma;
  out.B = Eigen::MatrixXd::Zero(2 * nv, nj);
  out.B.bottomRows(nv) = out.PhiSt;

  // N = blkdiag(N_c, N_c), N_c = null(Jc) from a column-pivoted QR of Jc^T
  Eigen::MatrixXd Nc;
  if (m > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(out.Jc.transpose());
    qr.setThreshold(def.rank_tolerance);
    out.rank = static_cast<int>(qr.rank());
    const Eigen::MatrixXd Qfull = qr.householderQ() * Eigen::MatrixXd::Identity(nv, nv);
    Nc = Qfull.rightCols(nv - out.rank);
  } else {
    out.rank = 0;
    Nc = Eigen::MatrixXd::Identity(nv, nv);
  }
  const int r = nv - out.rank;
  out.N = Eigen::MatrixXd::Zero(2 * nv, 2 * r);
  out.N.topLeftCorner(nv, r) = Nc;
  out.N.bottomRightCorner(nv, r) = Nc;
  out.A_m = out.N.transpose() * out.A * out.N;
  out.B_m = out.N.transpose() * out.B;
  out.ok = true;
  return out;
}

}  // namespace pushsim::control
