#include "control/model/contact.hpp"

#include <algorithm>
#include <stdexcept>

#include "control/model/algorithm_steps.hpp"
#include "control/model/checks.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/mass_factorization.hpp"

namespace pushsim::control {
namespace {

void checkContactData(const char* function, const Model& model, const Data& data,
                      const ContactSet& set, const ContactData& cdata) {
  detail::checkData(function, model, data);
  bool same = cdata.m == set.rows && cdata.nv == model.nv &&
              cdata.contact_frames.size() == set.contacts.size();
  for (std::size_t i = 0; same && i < set.contacts.size(); ++i) {
    same = cdata.contact_frames[i] == set.contacts[i].frame;
  }
  if (!same) {
    throw std::invalid_argument(std::string(function) +
                                ": ContactData was built for another contact set or model");
  }
}

// the dofs that move `body`, from the root down (ascending: the model is depth-first)
std::vector<int> chainOf(const Model& model, int body) {
  std::vector<int> chain;
  for (int b = body; b > 0; b = model.bodies[b].parent) chain.push_back(model.bodies[b].idx_v);
  for (int k = 5; k >= 0; --k) chain.push_back(k);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Y = L^-T Jc^T for the `Rows` rows of contact i starting at `row`: back-substitution along the
// contact's chain only, since a right-hand side supported on a root path keeps that support.
// The rows of one dof are contiguous in the row-major Y, so each step is a Rows-wide axpy.
template <int Rows>
void backSubstituteContact(const Data& data, ContactData& cdata, int i, int row) {
  const int begin = cdata.chain_begin[i];
  const int end = cdata.chain_begin[i + 1];
  for (int s = begin; s < end; ++s) {
    const int k = cdata.chain_dofs[s];
    cdata.Y.row(k).segment<Rows>(row) = cdata.Jc.col(k).segment<Rows>(row).transpose();
  }
  for (int s = end - 1; s >= begin; --s) {
    const int k = cdata.chain_dofs[s];
    const Eigen::Matrix<double, 1, Rows> yk = cdata.Y.row(k).segment<Rows>(row);
    for (int a = data.ancestor_begin[k]; a < data.ancestor_begin[k + 1]; ++a) {
      cdata.Y.row(data.ancestors[a]).segment<Rows>(row) -= data.L_values[a] * yk;
    }
    cdata.YD.row(k).segment<Rows>(row) = data.Dinv[k] * yk;
  }
}

// block (row_i, row_j) of G = Y^T D^-1 Y and its mirror: the chains of contacts i and j share
// their first `shared` dofs, and Y vanishes off a contact's chain
template <int RowsI, int RowsJ>
void delassusBlock(ContactData& cdata, int i, int shared, int row_i, int row_j) {
  Eigen::Matrix<double, RowsI, RowsJ> block = Eigen::Matrix<double, RowsI, RowsJ>::Zero();
  for (int s = cdata.chain_begin[i]; s < cdata.chain_begin[i] + shared; ++s) {
    const int k = cdata.chain_dofs[s];
    block.noalias() += cdata.Y.row(k).segment<RowsI>(row_i).transpose() *
                       cdata.YD.row(k).segment<RowsJ>(row_j);
  }
  cdata.G.block<RowsI, RowsJ>(row_i, row_j) = block;
  if (row_i != row_j) cdata.G.block<RowsJ, RowsI>(row_j, row_i) = block.transpose();
}

}  // namespace

ContactSet makeContactSet(const Model& model, const std::vector<ContactDef>& defs) {
  ContactSet set;
  for (const ContactDef& def : defs) {
    const int frame = model.findFrame(def.frame);
    if (frame < 0) {
      throw std::invalid_argument("makeContactSet: model '" + model.name + "' (" + model.source +
                                  ") has no frame '" + def.frame + "'");
    }
    for (const Contact& other : set.contacts) {
      if (other.frame == frame) {
        throw std::invalid_argument("makeContactSet: frame '" + def.frame + "' is listed twice");
      }
    }
    Contact c;
    c.frame = frame;
    c.type = def.type;
    c.rows = def.type == ContactType::Flat ? 6 : 3;
    c.row = set.rows;
    set.rows += c.rows;
    set.contacts.push_back(c);
  }
  return set;
}

ContactData::ContactData(const Model& model, const ContactSet& set)
    : m(set.rows),
      nv(model.nv),
      G_llt(set.rows),
      K_ldlt(6 + std::max(static_cast<int>(set.contacts.size()) - 1, 0)) {
  const int n = static_cast<int>(set.contacts.size());
  chain_begin.push_back(0);
  std::vector<std::vector<int>> chains;
  int rows = 0;
  for (const Contact& c : set.contacts) {
    if (c.frame < 0 || c.frame >= static_cast<int>(model.frames.size()) ||
        c.rows != (c.type == ContactType::Flat ? 6 : 3) || c.row != rows) {
      throw std::invalid_argument("ContactData: contact set does not match model '" + model.name +
                                  "' (frame index " + std::to_string(c.frame) + ")");
    }
    rows += c.rows;
    contact_frames.push_back(c.frame);
    chains.push_back(chainOf(model, model.frames[c.frame].body));
    chain_dofs.insert(chain_dofs.end(), chains.back().begin(), chains.back().end());
    chain_begin.push_back(static_cast<int>(chain_dofs.size()));
  }
  if (rows != m) throw std::invalid_argument("ContactData: contact set rows do not add up");
  shared_dofs.assign(static_cast<std::size_t>(n) * n, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const auto& chain_i = chains[i];
      const auto& chain_j = chains[j];
      std::size_t s = 0;
      while (s < chain_i.size() && s < chain_j.size() && chain_i[s] == chain_j[s]) ++s;
      shared_dofs[static_cast<std::size_t>(i) * n + j] = static_cast<int>(s);
    }
  }
  const int balance_rows = 6 + std::max(n - 1, 0);
  Jc = Eigen::MatrixXd::Zero(m, nv);
  Jcdot_v = Eigen::VectorXd::Zero(m);
  fc = Eigen::VectorXd::Zero(m);
  qdd = Eigen::VectorXd::Zero(nv);
  tau0 = Eigen::VectorXd::Zero(model.nj);
  fc0 = Eigen::VectorXd::Zero(m);
  z = Eigen::VectorXd::Zero(nv);
  Y = RowMajorMatrix::Zero(nv, m);
  YD = RowMajorMatrix::Zero(nv, m);
  G = Eigen::MatrixXd::Zero(m, m);
  rhs = Eigen::VectorXd::Zero(m);
  A = Eigen::MatrixXd::Zero(balance_rows, m);
  AW = Eigen::MatrixXd::Zero(balance_rows, m);
  W_inv = Eigen::VectorXd::Zero(m);
  b = Eigen::VectorXd::Zero(balance_rows);
  K = Eigen::MatrixXd::Zero(balance_rows, balance_rows);
  lambda = Eigen::VectorXd::Zero(balance_rows);
  gen_force = Eigen::VectorXd::Zero(nv);
  // factorize once so that the factorizations' status is set and ContactData copies cleanly
  G.setIdentity();
  G_llt.compute(G);
  G.setZero();
  K.setIdentity();
  K_ldlt.compute(K);
  K.setZero();
}

void contactJacobian(const Model& model, const Data& data, const ContactSet& set, ContactData& cdata) {
  checkContactData("contactJacobian", model, data, set, cdata);
  for (std::size_t i = 0; i < set.contacts.size(); ++i) {
    const Contact& c = set.contacts[i];
    const Frame& f = model.frames[c.frame];
    const Eigen::Vector3d r = data.X_WB[f.body] * f.X_BF.translation() - data.p_WRef;
    // columns outside the chain were zeroed at construction and never change
    for (int s = cdata.chain_begin[i]; s < cdata.chain_begin[i + 1]; ++s) {
      const int k = cdata.chain_dofs[s];
      const auto S = data.J_W.col(k);
      cdata.Jc.block<3, 1>(c.row, k) = S.head<3>() + S.tail<3>().cross(r);
      if (c.type == ContactType::Flat) cdata.Jc.block<3, 1>(c.row + 3, k) = S.tail<3>();
    }
  }
}

void contactJdotV(const Model& model, const Data& data, const ContactSet& set, ContactData& cdata) {
  checkContactData("contactJdotV", model, data, set, cdata);
  for (const Contact& c : set.contacts) {
    const Vector6d a = frameJdotV(model, data, c.frame, ReferenceFrame::LocalWorldAligned);
    cdata.Jcdot_v.segment(c.row, c.rows) = a.head(c.rows);
  }
}

bool contactDynamics(const Model& model, Data& data, const ContactSet& set, ContactData& cdata,
                     const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& tau) {
  checkContactData("contactDynamics", model, data, set, cdata);
  detail::checkSize("contactDynamics", "tau", tau.size(), model.nj);
  detail::massAndBias(model, data, q, v);
  bool ok = factorizeMassMatrix(model, data);
  contactJacobian(model, data, set, cdata);
  contactJdotV(model, data, set, cdata);

  // z = D^-1 L^-T (S^T tau - h), half of the unconstrained solve
  cdata.z = -data.h;
  cdata.z.tail(model.nj) += tau;
  solveLTransposeInPlace(data, cdata.z);
  cdata.z.array() *= data.Dinv.array();

  const int n = static_cast<int>(set.contacts.size());
  for (int i = 0; i < n; ++i) {
    const Contact& c = set.contacts[i];
    if (c.type == ContactType::Flat) {
      backSubstituteContact<6>(data, cdata, i, c.row);
    } else {
      backSubstituteContact<3>(data, cdata, i, c.row);
    }
  }
  // G = Y^T D^-1 Y block by block: two chains overlap only on their shared leading dofs
  for (int i = 0; i < n; ++i) {
    const Contact& ci = set.contacts[i];
    for (int j = i; j < n; ++j) {
      const Contact& cj = set.contacts[j];
      const int shared = cdata.shared_dofs[static_cast<std::size_t>(i) * n + j];
      const bool flat_i = ci.type == ContactType::Flat;
      const bool flat_j = cj.type == ContactType::Flat;
      if (flat_i && flat_j) {
        delassusBlock<6, 6>(cdata, i, shared, ci.row, cj.row);
      } else if (flat_i) {
        delassusBlock<6, 3>(cdata, i, shared, ci.row, cj.row);
      } else if (flat_j) {
        delassusBlock<3, 6>(cdata, i, shared, ci.row, cj.row);
      } else {
        delassusBlock<3, 3>(cdata, i, shared, ci.row, cj.row);
      }
    }
  }
  // rhs = -Jcdot v - Jc M^-1 (S^T tau - h) = -Jcdot v - Y^T z
  for (int i = 0; i < n; ++i) {
    const Contact& c = set.contacts[i];
    auto rhs = cdata.rhs.segment(c.row, c.rows);
    rhs = -cdata.Jcdot_v.segment(c.row, c.rows);
    for (int s = cdata.chain_begin[i]; s < cdata.chain_begin[i + 1]; ++s) {
      const int k = cdata.chain_dofs[s];
      rhs -= cdata.Y.row(k).segment(c.row, c.rows).transpose() * cdata.z[k];
    }
  }
  if (cdata.m > 0) {
    cdata.G_llt.compute(cdata.G);
    // a pivot that is round-off relative to the largest means dependent rows (redundant
    // contacts): the forces are then not unique
    bool regular = cdata.G_llt.info() == Eigen::Success;
    if (regular) {
      const auto pivots = cdata.G_llt.matrixLLT().diagonal();
      const double smallest = pivots.minCoeff();
      const double largest = pivots.maxCoeff();
      regular = smallest * smallest > 1e-12 * largest * largest;
    }
    if (!regular) {
      ok = false;
      ++data.numeric_warnings;
    }
    cdata.fc = cdata.G_llt.solve(cdata.rhs);
  }
  // qdd = L^-1 (z + D^-1 Y fc)
  cdata.qdd = cdata.z;
  for (int i = 0; i < n; ++i) {
    const Contact& c = set.contacts[i];
    const auto fc = cdata.fc.segment(c.row, c.rows);
    for (int s = cdata.chain_begin[i]; s < cdata.chain_begin[i + 1]; ++s) {
      const int k = cdata.chain_dofs[s];
      cdata.qdd[k] += cdata.YD.row(k).segment(c.row, c.rows).dot(fc);
    }
  }
  solveLInPlace(data, cdata.qdd);
  return ok;
}

}  // namespace pushsim::control
