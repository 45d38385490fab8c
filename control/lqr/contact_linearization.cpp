#include "control/lqr/contact_linearization.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <stdexcept>

#include "control/model/configuration.hpp"
#include "control/model/data.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"

namespace pushsim::control {
namespace {

// Jc of full rank: Gamma by central differences of contactDynamics() on the tangent space
// (3.16-3.18), Phi S^T in closed form (3.6), qdd0
bool linearizeFullRank(const Model& model, const ContactSet& contacts, Data& data,
                       ContactData& cdata, const Eigen::VectorXd& q0, const Eigen::VectorXd& tau0,
                       const ContactLinearizationDef& def, ContactLinearization& out) {
  const int nv = model.nv;
  const int nj = model.nj;
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(nv);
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
      return false;
    }
    out.Gamma.col(i) = (f_plus - cdata.qdd) / (2.0 * h);
  }

  // Phi S^T = (M^-1 - M^-1 Jc^T (Jc M^-1 Jc^T)^-1 Jc M^-1) S^T at q0 (3.6)
  if (!contactDynamics(model, data, contacts, cdata, q0, v0, tau0)) {
    out.message = "the contact dynamics are singular at q0 (redundant contacts?)";
    return false;
  }
  out.qdd0 = cdata.qdd;
  const Eigen::LLT<Eigen::MatrixXd> m_llt(data.M);
  if (m_llt.info() != Eigen::Success) {
    out.message = "the mass matrix is not positive definite at q0";
    return false;
  }
  Eigen::MatrixXd St = Eigen::MatrixXd::Zero(nv, nj);
  St.bottomRows(nj).setIdentity();
  const Eigen::MatrixXd MinvSt = m_llt.solve(St);
  if (contacts.rows > 0) {
    const Eigen::MatrixXd MinvJt = m_llt.solve(out.Jc.transpose());
    const Eigen::LLT<Eigen::MatrixXd> g_llt(out.Jc * MinvJt);
    if (g_llt.info() != Eigen::Success) {
      out.message = "Jc M^-1 Jc^T is singular at q0 (redundant contacts?)";
      return false;
    }
    out.PhiSt = MinvSt - MinvJt * g_llt.solve(out.Jc * MinvSt);
  } else {
    out.PhiSt = MinvSt;
  }
  return true;
}

// An LLT that counts as regular only if its smallest pivot is not round-off against its
// largest (the test contactDynamics() applies to Jc M^-1 Jc^T)
bool regularLlt(const Eigen::LLT<Eigen::MatrixXd>& llt) {
  if (llt.info() != Eigen::Success) return false;
  const auto pivots = llt.matrixLLT().diagonal();
  return pivots.size() == 0 || pivots.minCoeff() * pivots.minCoeff() > 1e-12 * pivots.maxCoeff() * pivots.maxCoeff();
}

// Jc of rank r < m at q0 (see the header): the constraints are enforced along P, an
// orthonormal basis of range(Jc(q0)), at q0 and at every sample, so that the forces along the
// uncontrollable directions (the squeeze between two feet) stay zero: at q0 the forces are
// the minimum-norm least-squares solution pinv(G) rhs, G = Jc M^-1 Jc^T = P (P^T G P) P^T.
bool linearizeProjected(const Model& model, const ContactSet& contacts, Data& data,
                        ContactData& cdata, const Eigen::VectorXd& q0, const Eigen::VectorXd& tau0,
                        const ContactLinearizationDef& def, ContactLinearization& out) {
  const int nv = model.nv;
  const int nj = model.nj;
  const int m = contacts.rows;
  const int r = out.rank;
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(nv);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> range_qr(out.Jc);
  range_qr.setThreshold(def.rank_tolerance);
  const Eigen::MatrixXd P =
      (range_qr.householderQ() * Eigen::MatrixXd::Identity(m, m)).leftCols(r);
  const std::string rank_text = "Jc has rank " + std::to_string(r) + " of " + std::to_string(m);

  // qdd at (q, 0, tau0) with the contact forces restricted to range(P); false if singular
  Eigen::VectorXd gen(nv);
  auto dynamics = [&](const Eigen::VectorXd& q, Eigen::VectorXd& qdd) {
    contactDynamics(model, data, contacts, cdata, q, v0, tau0);  // fills M, h, Jc, G, rhs
    const Eigen::LLT<Eigen::MatrixXd> m_llt(data.M);
    const Eigen::LLT<Eigen::MatrixXd> g_llt(P.transpose() * cdata.G * P);
    if (m_llt.info() != Eigen::Success || !regularLlt(g_llt)) return false;
    const Eigen::VectorXd fc = P * g_llt.solve(P.transpose() * cdata.rhs);
    gen = -data.h;
    gen.tail(nj) += tau0;
    gen.noalias() += cdata.Jc.transpose() * fc;
    qdd = m_llt.solve(gen);
    return true;
  };

  out.Gamma.resize(nv, nv);
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd q(model.nq), f_plus(nv), f_minus(nv);
  const double h = def.fd_step;
  for (int i = 0; i < nv; ++i) {
    dq[i] = h;
    integrate(model, q0, dq, 1.0, q);
    bool good = dynamics(q, f_plus);
    dq[i] = -h;
    integrate(model, q0, dq, 1.0, q);
    good = dynamics(q, f_minus) && good;
    dq[i] = 0.0;
    if (!good) {
      out.message = rank_text + " and its range still loses rank near q0";
      return false;
    }
    out.Gamma.col(i) = (f_plus - f_minus) / (2.0 * h);
  }

  if (!dynamics(q0, out.qdd0)) {
    out.message = rank_text + ", and the mass matrix or P^T Jc M^-1 Jc^T P is singular at q0";
    return false;
  }
  // Phi S^T = (M^-1 - M^-1 Jc^T P (P^T Jc M^-1 Jc^T P)^-1 P^T Jc M^-1) S^T at q0
  const Eigen::LLT<Eigen::MatrixXd> m_llt(data.M);
  Eigen::MatrixXd St = Eigen::MatrixXd::Zero(nv, nj);
  St.bottomRows(nj).setIdentity();
  const Eigen::MatrixXd MinvSt = m_llt.solve(St);
  const Eigen::MatrixXd JcP = P.transpose() * cdata.Jc;  // r x nv
  const Eigen::MatrixXd MinvJtP = m_llt.solve(JcP.transpose());
  const Eigen::LLT<Eigen::MatrixXd> g_llt(JcP * MinvJtP);
  out.PhiSt = MinvSt - MinvJtP * g_llt.solve(JcP * MinvSt);
  return true;
}

}  // namespace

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

  // the rank of Jc at q0 decides how the contact forces are solved for (see the header)
  const int m = contacts.rows;
  contactDynamics(model, data, contacts, cdata, q0, v0, tau0);  // Jc at q0, whatever its rank
  out.Jc = cdata.Jc;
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
  const bool done = out.rank < m
                        ? linearizeProjected(model, contacts, data, cdata, q0, tau0, def, out)
                        : linearizeFullRank(model, contacts, data, cdata, q0, tau0, def, out);
  if (!done) return out;

  // state space (3.14-3.15), Lambda = 0 at v = 0
  out.A = Eigen::MatrixXd::Zero(2 * nv, 2 * nv);
  out.A.topRightCorner(nv, nv).setIdentity();
  out.A.bottomLeftCorner(nv, nv) = out.Gamma;
  out.B = Eigen::MatrixXd::Zero(2 * nv, nj);
  out.B.bottomRows(nv) = out.PhiSt;

  // N = blkdiag(N_c, N_c), N_c = null(Jc) from the column-pivoted QR of Jc^T above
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
