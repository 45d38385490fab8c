#pragma once
// CoP guard: ankle torque limits that keep each supporting foot flat.
//
// The LQR is designed for feet welded to the ground (thesis eqs. 3.3-3.4), so it commands
// whatever ankle torques the linear model asks for. A real foot can only push: its centre of
// pressure (CoP) must stay inside the sole. When a large push makes the LQR ask for more, the
// foot rolls about its edge; the light foot then sits behind a stiff ankle gain, and the
// sampled loop oscillates at the Nyquist rate within milliseconds. The guard clamps the two
// ankle torques of each supporting foot to what the sole can transmit.
//
// Static moment balance of the foot about its ankle centre a (sole frame S, foot flat; the
// ankle axes intersect at a, so the shank transmits the joint torques as moment), with the
// ground force (f_x, f_y, f_z) at the CoP (x, y, 0) and the foot weight m g at p_f:
//     tau_pitch s_p = (x - a_x) f_z + a_z f_x - (p_fx - a_x) m g           s_p = u_pitch . e_y
//     tau_roll  s_r = -(y - a_y) f_z - a_z f_y + (p_fy - a_y) m g          s_r = u_roll . e_x
// The foot sensors give f_z and the CoP, not the horizontal force (large during a push:
// a_z f_x moves the CoP by several cm). So each tick the guard measures the unexplained part
//     b = tau_prev s - [(x_meas - a_x) f_z + weight term]
// from the torque it let through on the previous tick and the CoP that torque produced, and
// bounds the next torque to put the CoP at most at the sole edges shrunk by `margin`:
//     tau s in [(x_lo - a_x) f_z + weight term + b, (x_hi - a_x) f_z + weight term + b].
// Without a CoP reading (foot in the air) b = 0.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "control/model/model.hpp"

namespace pushsim::control {

struct FootGuard {
  std::string sole_frame;
  int pitch_joint = -1;       // joint whose axis is the sole's y axis (ankle_fe); -1: none
  int roll_joint = -1;        // joint whose axis is the sole's x axis (ankle_aa); -1: none
  double pitch_sign = 1.0;    // u_pitch . e_y (|.| >= 0.9; +-1 when the axes are aligned)
  double roll_sign = 1.0;     // u_roll . e_x (|.| >= 0.9)
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  // sole pose at the posture (the
                                                           // foot stays there while it holds)
  Eigen::Vector3d p_SAnkle = Eigen::Vector3d::Zero();  // ankle centre in the sole frame [m]
  Eigen::Vector3d p_SFoot = Eigen::Vector3d::Zero();   // foot CoM in the sole frame [m]
  double foot_weight = 0.0;   // m g of the foot body [N]
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;  // sole extents [m], sole frame
};

/// What the foot sensors read on one tick.
struct FootReading {
  double normal_force = 0.0;  // [N]
  Eigen::Vector3d cop_W = Eigen::Vector3d::Zero();  // CoP in world [m]; non-finite: no contact
};

struct CopGuard {
  bool enabled = false;
  double margin = 0.0;          // shrinks the sole on every side [m]
  std::vector<FootGuard> feet;  // supporting feet, left first
};

/// Per-foot memory of the guard: the torques it let through last tick.
struct CopGuardState {
  Eigen::Vector2d tau_prev[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // pitch, roll
  bool has_prev = false;
};

/// Builds the guard of a foot: its ankle pitch and roll joints (the nearest joints of the
/// sole body's chain whose axes pass through the ankle centre, the foot's own joint origin,
/// along the sole's y and x axes at q; -1 where the chain has none, which the clamp then
/// leaves alone), its sole rectangle (the bottom face of the foot body's collision boxes) and
/// its weight.
/// @throws std::invalid_argument naming the frame if it has no collision box.
FootGuard makeFootGuard(const Model& model, const Eigen::VectorXd& q, const std::string& sole_frame);

/// The interval [lo, hi] of the pitch and roll torques [N m] that put the CoP inside the sole
/// shrunk by `margin`, for the normal force fz [N] (clamped at >= 0) and the measured offsets
/// b (pitch, roll) [N m] of the moment balance.
void footTorqueBounds(const FootGuard& foot, double fz, double margin, const Eigen::Vector2d& b,
                      Eigen::Vector2d& pitch, Eigen::Vector2d& roll);

/// The offsets b (pitch, roll) [N m] that the reading shows for the torques tau_prev
/// (pitch, roll) applied on the last tick; zero without a CoP.
Eigen::Vector2d footTorqueOffset(const FootGuard& foot, const FootReading& reading,
                                 const Eigen::Vector2d& tau_prev);

/// Clamps the ankle torques of tau (size nj) in place. readings: one per guard foot, in
/// order. Returns how many torques were clamped. No allocation.
int applyCopGuard(const CopGuard& guard, const FootReading* readings, CopGuardState& state,
                  Eigen::VectorXd& tau);

}  // namespace pushsim::control
