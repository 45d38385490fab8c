#pragma once
// A standing posture for any humanoid: both soles flat and level on the ground (z = 0), at
// (0, +-width/2, 0) facing +x, the base at its seed orientation, the CoM over the middle of
// the support (x = y = 0) at a chosen height, or at the height a chosen knee bend gives.
// `pushsim pose` (app/cli/pose_command) writes the result as a named posture.
//
// Gauss-Newton on the stacked residual (the legs are the joints on the paths from the base to
// the soles; every other joint keeps its seed angle):
//     r = [ p_WS - p_WS*,  log(R_WS)              6 per sole, world axes   [m, rad]
//           p_WCom,xy                             2                        [m]
//           p_WCom,z - height  |  mean knee - bend  1                      [m | rad]
//           log(R_WB0^T R_WB)                     3, base axes             [rad]
//           q_j - q0_j                            one per held joint       [rad] ]
// Each step is the minimum-norm least-squares solution of J dv = -r plus the move towards the
// seed in the null space of J, (I - J+ J) (q_seed [-] q), so a leg with more than six joints
// (our humanoid's hip and ankle rotation) ends as near the seed as the targets allow; the
// iteration stops when |r| and that move are both below the tolerance.
//
// The knee of a leg is the middle one of the leg's three joints whose axes are along the
// world y axis at the seed (hip, knee and ankle pitch); a leg without exactly three has no
// knee this code can name, and the knee bend target is refused for it.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "control/model/model.hpp"

namespace pushsim::control {

struct StandingPostureDef {
  std::string left_sole;   // sole frames: the sole's centre, z out of the sole, x forward
  std::string right_sole;
  double width = 0.2;      // distance between the sole centres along y [m], > 0
  bool by_knee_bend = false;  // false: the CoM at com_height; true: the knees at knee_bend
  double com_height = 0.0;    // [m] above the ground, > 0
  double knee_bend = 0.0;     // [rad], the knee joints' angle (the URDF's sign)
  double tolerance = 1e-10;   // on |r|
  int max_iterations = 100;
};

struct StandingPostureResult {
  Eigen::VectorXd q;  // size nq
  double residual = std::numeric_limits<double>::infinity();  // |r| at q
  int iterations = 0;
  bool converged = false;
  std::vector<int> knees;  // the knee joint (0..nj-1) of the left and the right leg, or empty
  std::vector<int> outside_limits;  // joints outside their URDF limits at q
};

/// The knee joint of the leg that carries `sole_frame`, at configuration q (see the top of
/// this file). @throws std::invalid_argument naming the sole when the leg has no such knee.
int legKnee(const Model& model, const Eigen::VectorXd& q, const std::string& sole_frame);

/// The posture from the seed q0 (its base orientation and every joint off the legs are
/// kept). A seed knee within 0.1 rad of straight is bent first (the knee's column of the
/// sole Jacobian vanishes at a straight leg, and Gauss-Newton could not bend it).
/// @throws std::invalid_argument on wrong sizes, unknown frames, non-finite or non-positive
///   targets, or a knee bend target for legs without a knee (legKnee).
StandingPostureResult standingPosture(const Model& model, const Eigen::VectorXd& q0,
                                      const StandingPostureDef& def);

}  // namespace pushsim::control
