#pragma once
// Sparse factorization of the joint-space inertia matrix, M = L^T D L (Featherstone,
// "Rigid Body Dynamics Algorithms", 2008, sec. 6.5: the LTDL factorization). L is unit lower
// triangular with the sparsity of the kinematic tree: L(k, i) != 0 only if dof i is an
// ancestor of dof k (Data::dof_parent). Factorizing costs sum_k depth(k)^2 / 2 and creates no
// fill-in, so nothing dense nv x nv is ever inverted; a solve costs two passes over the
// non-zeros of L.
#include <Eigen/Core>

#include "control/model/data.hpp"
#include "control/model/model.hpp"

namespace pushsim::control {

/// Factorizes data.M into data.L_values, data.D, data.Dinv. @pre data.M is current (crba).
/// @return false (and ++data.numeric_warnings) if a pivot is not positive and finite,
///   i.e. M is not positive definite; the factor is then unusable.
bool factorizeMassMatrix(const Model& model, Data& data);

/// x <- M^-1 x. @pre factorizeMassMatrix. @throws std::invalid_argument on a wrong size.
void solveMassInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x);

/// x <- L^-T x (the first half of a solve).
void solveLTransposeInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x);

/// x <- L^-1 x (the last half of a solve).
void solveLInPlace(const Data& data, Eigen::Ref<Eigen::VectorXd> x);

}  // namespace pushsim::control
