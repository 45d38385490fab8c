#pragma once
// Rigid contacts and contact-consistent dynamics (thesis eqs. 3.1, 3.3-3.7; CONTROL_NOTES §2).
//
// A contact holds a named frame of the model fixed in the world:
// - ContactType::Flat  (a foot flat on the ground): 6 rows, the frame's linear and angular
//   velocity vanish. Its force is the wrench (f; n) [N; N m] the environment exerts on the
//   robot, at the frame origin, in world axes.
// - ContactType::Point: 3 rows, the frame origin's velocity vanishes. Its force f [N] is in
//   world axes.
// The contacts of a ContactSet are stacked in their order: rows [row, row + rows) of Jc,
// Jcdot v and fc belong to contact i. Jc is the LocalWorldAligned frame Jacobian (6 or 3
// rows), so Jc^T fc is the generalized force of the contact wrenches and
//     M qdd + h = S^T tau + Jc^T fc                       (3.1)
//     Jc v = 0,  Jc qdd + Jcdot v = 0                     (3.3, 3.4)
// Eliminating fc (the sign of 3.7 re-derived in CONTROL_NOTES §2):
//     fc  = (Jc M^-1 Jc^T)^-1 (-Jcdot v - Jc M^-1 (S^T tau - h))
//     qdd = M^-1 (S^T tau - h + Jc^T fc)  =  Phi (S^T tau - h) - M^-1 Jc^T (Jc M^-1 Jc^T)^-1 Jcdot v
// with Phi of eq. 3.6. The implementation never forms M^-1: it uses M = L^T D L
// (mass_factorization.hpp), Y = L^-T Jc^T (which keeps the sparsity of Jc^T), and
//     Jc M^-1 Jc^T = Y^T D^-1 Y,   Jc M^-1 f = Y^T z,   qdd = L^-1 (z + D^-1 Y fc)
// with z = D^-1 L^-T (S^T tau - h): one pass of L^-T, one of L^-1, no dense inverse.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

enum class ContactType { Flat, Point };

/// How a contact is named in a configuration (by frame name).
struct ContactDef {
  std::string frame;
  ContactType type = ContactType::Flat;
};

struct Contact {
  int frame = -1;  // Model::frames index
  ContactType type = ContactType::Flat;
  int row = 0;     // first row in the stacked Jc, Jcdot v, fc
  int rows = 6;    // 6 (Flat) or 3 (Point)
};

/// An immutable list of contacts, built once like the Model.
struct ContactSet {
  std::vector<Contact> contacts;
  int rows = 0;  // m, the total number of constraint rows
};

/// Builds a contact set from frame names.
/// @throws std::invalid_argument naming the frame if it is unknown or listed twice.
ContactSet makeContactSet(const Model& model, const std::vector<ContactDef>& defs);

/// Results and scratch of the contact algorithms for one (Model, ContactSet); built once.
struct ContactData {
  /// @throws std::invalid_argument if the set refers to frames the model does not have.
  ContactData(const Model& model, const ContactSet& set);

  int m = 0;   // constraint rows
  int nv = 0;
  Eigen::MatrixXd Jc;       // m x nv stacked contact Jacobian (contactJacobian)
  Eigen::VectorXd Jcdot_v;  // m, Jcdot v (contactJdotV)
  Eigen::VectorXd fc;       // m contact forces of contactDynamics [N, N m]
  Eigen::VectorXd qdd;      // nv accelerations of contactDynamics

  // gravity compensation results (gravity_compensation.hpp)
  Eigen::VectorXd tau0;  // nj joint torques holding the posture [N m]
  Eigen::VectorXd fc0;   // m contact forces that go with them [N, N m]

  // --- scratch ----------------------------------------------------------------------------
  std::vector<int> chain_dofs;    // per contact, the dofs that move its frame, ascending
  std::vector<int> chain_begin;   // contact i's dofs: chain_dofs[chain_begin[i], chain_begin[i+1])
  std::vector<int> shared_dofs;   // n x n: number of leading dofs two contacts' chains share
  std::vector<int> contact_frames;  // frame of each contact, to recognise the set
  Eigen::VectorXd z;              // nv, D^-1 L^-T (S^T tau - h): M^-1 (S^T tau - h) = L^-1 z
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajorMatrix Y;               // nv x m, L^-T Jc^T; a contact's rows of a dof are contiguous
  RowMajorMatrix YD;              // nv x m, D^-1 L^-T Jc^T
  Eigen::MatrixXd G;              // m x m, Jc M^-1 Jc^T
  Eigen::LLT<Eigen::MatrixXd> G_llt;
  Eigen::VectorXd rhs;            // m
  // gravity compensation: min ||W^1/2 fc||^2 s.t. A fc = b
  Eigen::MatrixXd A;              // k x m, k = 6 + max(n - 1, 0)
  Eigen::MatrixXd AW;             // k x m, A W^-1
  Eigen::VectorXd W_inv;          // m
  Eigen::VectorXd b;              // k
  Eigen::MatrixXd K;              // k x k, A W^-1 A^T
  Eigen::LDLT<Eigen::MatrixXd> K_ldlt;
  Eigen::VectorXd lambda;         // k
  Eigen::VectorXd gen_force;      // nv
};

/// cdata.Jc for the configuration of the last forwardKinematics(q).
void contactJacobian(const Model& model, const Data& data, const ContactSet& set, ContactData& cdata);

/// cdata.Jcdot_v for the state of the last forwardKinematics(q, v).
void contactJdotV(const Model& model, const Data& data, const ContactSet& set, ContactData& cdata);

/// Contact-consistent forward dynamics: cdata.qdd and cdata.fc for joint torques tau
/// (size nj) [N m] (see the top of this file). Also fills data.M, data.h, cdata.Jc,
/// cdata.Jcdot_v and the kinematics of (q, v).
/// @return false if M or Jc M^-1 Jc^T is not positive definite (Jc rank deficient: redundant
///   contacts); the results are then invalid and data.numeric_warnings is incremented.
/// @throws std::invalid_argument on wrong sizes or data built for another model or set.
bool contactDynamics(const Model& model, Data& data, const ContactSet& set, ContactData& cdata,
                     const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& tau);

}  // namespace pushsim::control
