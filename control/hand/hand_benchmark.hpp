#pragma once
// The QP1 / QP2 comparison of thesis sec. 5.4.1, as a reusable, deterministic function.
//
// The thesis states only: mu in [0.1, 1], dZ in [-0.05, 0.05] m, S_z in [-0.02, 0.02] m,
// 5,000 random friction-cone orientations and CoM accelerations, 2,000,000 cases. The rest
// (contact point, CoM height, force limit, kappa, the distributions) is not given. These
// are the choices made here, all fields of HandBenchmarkDef:
//  - Robot: HandDef defaults (62.5 kg, g = 9.81, kappa = 1, min_foot_load = 50 N), CoM at
//    p_WCom = (0, 0, 0.78) m (thesis CoM height). Only p_xy - a enters eq. 5.12, so the
//    horizontal CoM position is a free origin.
//  - Contact: p_WC = (0, 0.5, 1.0) m, a wall point 0.5 m to the robot's left at 1 m height
//    (the thesis keeps the feet >= 0.35 m from the wall), fn_max = 200 N.
//  - A pool of pool_size (5,000) random draws, each a friction-cone orientation and a CoM
//    acceleration:
//      normal n uniform (in area) on the spherical cap of half-angle normal_max_tilt
//      (default 90 deg: every surface orientation that faces the robot) around the wall
//      normal nominal_normal = (0, -1, 0); the tangent pair (b, t) rotated about n by an
//      angle uniform in [0, 2 pi); R_CW = [b; t; n];
//      CoM acceleration a_x, a_y each uniform in [-acc_max, acc_max], acc_max = 2 m/s^2
//      (the LIPM acceleration g (c - Z) / c_z for a ZMP up to 0.16 m from the CoM).
//  - Case i uses pool entry i mod pool_size and its own draw of mu uniform in
//    [mu_min, mu_max] and dZ_x, dZ_y each uniform in [-0.05, 0.05] m (dz_max). QP2 and the exact
//    QP2 get the slack box [-slack_max, slack_max]^2.
//  - Random numbers: SplitMix64 streams keyed by (seed, stream, index), one per pool entry
//    and one per case, so case i is the same whatever the thread count. Sums are formed
//    per block of 4096 cases and added in block order: results are bit-identical for any
//    number of threads.
// Per case: QP1 (exact shift), QP2 with the McCormick envelope (the thesis' QP2) and the
// exact convex QP2 (force_qp2_exact.hpp). A success is a feasible QP. The mean force is the
// mean of |f_W| over the successes of that QP.
#include <cstdint>

#include <Eigen/Core>

#include "control/hand/hand_types.hpp"

namespace pushsim::control {

struct HandBenchmarkDef {
  std::int64_t cases = 2'000'000;
  std::uint64_t seed = 1;
  int pool_size = 5000;         // orientation + acceleration draws shared by the cases
  double mu_min = 0.1;          // [-]
  double mu_max = 1.0;          // [-]
  // dZ_x, dZ_y uniform in [-dz_max.x, dz_max.x] x [-dz_max.y, dz_max.y] [m]
  Eigen::Vector2d dz_max = Eigen::Vector2d::Constant(0.05);
  double slack_max = 0.02;      // S_z per axis in [-slack_max, slack_max] [m]
  double acc_max = 2.0;         // CoM acceleration per axis in [-acc_max, acc_max] [m/s^2]
  double normal_max_tilt = 1.5707963267948966;  // half-angle of the normal cap [rad]
  Eigen::Vector3d nominal_normal = Eigen::Vector3d(0.0, -1.0, 0.0);  // unit, world
  Eigen::Vector3d p_WCom = Eigen::Vector3d(0.0, 0.0, 0.78);          // [m]
  Eigen::Vector3d p_WC = Eigen::Vector3d(0.0, 0.5, 1.0);             // [m]
  double fn_max = 200.0;        // [N]
  HandDef hand;
};

HandBenchmarkDef defaultHandBenchmarkDef();

/// @throws std::invalid_argument naming the field (HandBenchmarkDef.cases, ...).
void validateHandBenchmarkDef(const HandBenchmarkDef& def);

struct ForceStats {
  std::int64_t successes = 0;
  double success_rate = 0.0;  // successes / cases [-]
  double mean_force = 0.0;    // mean |f_W| over successes [N]
  double max_force = 0.0;     // [N]
};

struct HandBenchmarkResult {
  std::int64_t cases = 0;
  ForceStats qp1;        // exact shift dZ (thesis QP1)
  ForceStats qp2;        // McCormick relaxation (thesis QP2)
  ForceStats qp2_exact;  // exact convex QP2
  // QP2 (McCormick) solutions against the unrelaxed eq. 5.17, over its successes:
  double qp2_max_line_gap = 0.0;           // max |W - S_z f_z| / p_z [N]
  double qp2_mean_line_gap = 0.0;          // [N]
  double qp2_max_pyramid_violation = 0.0;  // unrelaxed force vs eq. 5.14 [N]
  double qp2_max_zmp_error = 0.0;          // realised shift vs dZ + S_relaxed [m]
  std::int64_t qp2_gap_cases = 0;          // successes with line gap > 1 mN
  // the slack each relaxed force realises (eq. 5.9), against the slack box: ~0 because the
  // envelope is exact in the force (force_qp2.hpp)
  double qp2_max_consistent_slack_violation = 0.0;  // [m]
  double qp2_exact_max_zmp_error = 0.0;    // exact QP2: realised shift vs dZ + S_z [m]
  // cross-checks that must be zero: a failed QP (iteration limit), and breaks of the
  // containments QP1 feasible => exact QP2 feasible => McCormick feasible with
  // cost(McCormick) <= cost(exact) <= cost(QP1)
  std::int64_t solver_failures = 0;
  std::int64_t ordering_violations = 0;
};

/// Runs def.cases cases on n_threads threads (<= 0: all hardware threads).
/// Deterministic: the result depends on def only, not on n_threads.
/// @throws std::invalid_argument from validateHandBenchmarkDef().
HandBenchmarkResult runHandBenchmark(const HandBenchmarkDef& def, int n_threads);

}  // namespace pushsim::control
