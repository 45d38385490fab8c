#pragma once
// The contact wrench of a flat sole, as the walking stack's QPs see it: the rows that keep it
// physical and the cost that spreads it. Shared by the feed-forward split
// (feedforward_torque.hpp) and the whole-body inverse-dynamics QP (control/wbc/id_qp.hpp), so
// both speak about the same wrench with the same rows.
//
// The wrench (f; n) [N; N m] is the one the ground exerts on the robot, at the sole origin o,
// in world axes (contact.hpp's convention for a Flat contact). With the sole's axes s_x, s_y,
// s_z (the columns of R_WS) and the sole flat on the ground, the centre of pressure in sole
// coordinates is
//     CoP x = -(s_y . n) / (s_z . f),    CoP y = (s_x . n) / (s_z . f).
// The rows C [f; n] >= d (soleWrenchRows), all homogeneous in the wrench except the first:
//     s_z . f >= min_force                                   (0: the sole keeps pushing)
//     x_lo (s_z . f) <= -s_y . n <= x_hi (s_z . f)           (1, 2: CoP x inside the sole)
//     y_lo (s_z . f) <=  s_x . n <= y_hi (s_z . f)           (3, 4: CoP y inside the sole)
//     |s_x . f| <= mu (s_z . f),  |s_y . f| <= mu (s_z . f)  (5-8: the friction pyramid)
// with [x_lo, x_hi] x [y_lo, y_hi] the rectangle shrunk by `margin` on every side, and
// optionally (soleTorsionRows)
//     |s_z . n| <= rho (s_z . f)                             (the sole does not twist)
#include <Eigen/Core>

#include "control/model/spatial.hpp"
#include "control/walking/sole_pose.hpp"

namespace pushsim::control {

/// How a net wrench is split between supporting soles, and what each sole can take: the cost
/// of a sole's wrench and the parameters of its rows (see the top of the file). Used by the
/// feed-forward split as its Def and embedded in the ID-QP's Def.
struct ContactForceDistributionDef {
  double tangential_weight = 1.0;  // w_t [1/N^2]
  double normal_weight = 1e-4;     // w_n [1/N^2]; > 0 keeps the QP strictly convex
  double cop_length = 0.05;        // L: CoP offset that costs like a tangential force equal
                                   // to the load [m]
  double min_force = 0.0;          // [N]
  double margin = 0.01;            // the soles shrunk by this [m]
  double friction = 0.7;           // mu of the pyramid [-]
};

/// @throws std::invalid_argument naming the field.
void validateContactForceDistributionDef(const ContactForceDistributionDef& def);

constexpr int kSoleWrenchRows = 9;   // load, CoP, friction pyramid
constexpr int kSoleTorsionRows = 2;  // |n_z| <= rho f_z

/// The 9 rows C [f; n] >= d of one sole (see the top of the file). C is 9 x 6, d has size 9.
/// No allocation.
void soleWrenchRows(const SoleRectangle& sole, const Eigen::Matrix3d& R_WS, double min_force,
                    double margin, double friction, Eigen::Ref<Eigen::MatrixXd> C,
                    Eigen::Ref<Eigen::VectorXd> d);

/// The 2 rows rho (s_z . f) -/+ (s_z . n) >= 0. C is 2 x 6, d has size 2. No allocation.
void soleTorsionRows(const Eigen::Matrix3d& R_WS, double torsion, Eigen::Ref<Eigen::MatrixXd> C,
                     Eigen::Ref<Eigen::VectorXd> d);

/// The cost matrix W_s of one sole's wrench w = (f; n) at its origin o: the cost is w^T W_s w
/// with
///     w^T W_s w = w_t |f_tangential|^2 + w_n f_normal^2 + |n_c|^2 / L^2,
/// n_c = n - (c - o) x f the moment about the sole's centre point c, d_W = c - o in world
/// axes [m]. Moments cost, normal forces (almost) do not: the split puts the load under the
/// ZMP with each CoP as central as the net wrench allows.
Matrix6d soleWrenchCost(const ContactForceDistributionDef& def, const Eigen::Matrix3d& R_WS,
                        const Eigen::Vector3d& d_W);

/// The CoP (x, y) in sole coordinates [m] of a wrench at the sole origin (world axes);
/// NaN if the sole does not push (s_z . f <= 0).
Eigen::Vector2d soleCop(const Vector6d& wrench, const Eigen::Matrix3d& R_WS);

}  // namespace pushsim::control
