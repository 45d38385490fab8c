#pragma once
// Inputs and outcomes of the hand-contact optimizations of thesis ch. 5 (sec. 5.3.3-5.3.4).
//
// Frames and signs:
//  - World W: z up, ground plane z = 0 (the LIPM foot plane of eq. 5.3).
//  - f_W is the force the wall exerts ON THE ROBOT at the hand (the f_c of eq. 5.1). The
//    hand pushes the wall, so the wall pushes back along the surface's outward normal.
//  - Contact frame C: R_CW maps world vectors to [b, t, n] (eq. 5.13): its rows are two
//    tangents b, t and the outward unit normal n (out of the surface, towards the robot),
//    all in world coordinates. f_C = R_CW f_W = [f_b, f_t, f_n], f_n >= 0 when pushing.
#include <Eigen/Core>

namespace pushsim::control {

/// Robot and cost parameters shared by QP1, QP2 and the contact selection.
struct HandDef {
  double mass = 62.5;      // robot mass [kg] (thesis sec. 5.4.2)
  double gravity = 9.81;   // [m/s^2]
  double kappa = 1.0;      // weight of f_n^2 in the cost f_b^2 + f_t^2 + kappa f_n^2 [-], > 0
  // the feet must still carry this much weight: fc_z <= mass g - min_foot_load [N]. It keeps
  // the denominator of eq. 5.9 positive (a hand that lifts the robot has no ZMP).
  double min_foot_load = 50.0;
  // QP2 (McCormick): weight of |S_z|^2 added to the cost [N^2/m^2]. The force cost does
  // not depend on S_z, so without it the Hessian is singular; 1 N^2/m^2 moves the cost by
  // at most 8e-4 N^2 over |S_z| <= 0.02 m and picks the smallest slack among ties.
  double slack_weight = 1.0;
};

HandDef defaultHandDef();

/// @throws std::invalid_argument naming the field (HandDef.mass, ...) if a value is not
///   finite and positive (min_foot_load may be 0 but must be < mass g).
void validateHandDef(const HandDef& def);

/// LIPM state at one horizon step (c and cdd of eq. 5.3).
struct ComState {
  Eigen::Vector3d p_WCom = Eigen::Vector3d(0.0, 0.0, 0.78);  // CoM position [m], c_z > 0
  Eigen::Vector2d a_WCom_xy = Eigen::Vector2d::Zero();       // horizontal CoM accel [m/s^2]
};

/// A point on a surface the hand may push, with its friction pyramid (eq. 5.14).
struct ContactCandidate {
  Eigen::Vector3d p_WC = Eigen::Vector3d(0.0, 0.5, 1.0);  // contact point [m], p_z > 0
  Eigen::Matrix3d R_CW = Eigen::Matrix3d::Identity();     // rows b, t, n in world (rotation)
  double mu = 1.0;                                        // friction coefficient [-], > 0
  double fn_max = 200.0;                                  // normal force limit [N], > 0
};

/// Box for the ZMP slack S_z of QP2 (eq. 5.16), per axis x, y [m].
struct SlackBox {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(-0.02);
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(0.02);
};

enum class HandStatus {
  Optimal,        // solution found
  Infeasible,     // no force satisfies the constraints
  InvalidInput,   // NaN, non-positive height/mu/limits, R_CW not a rotation, ...
  SolverFailure,  // the QP solver stopped without an answer (iteration limit)
};

/// "optimal", "infeasible", ... (static strings).
const char* toString(HandStatus status);

/// A hand force and its cost.
struct HandForce {
  HandStatus status = HandStatus::InvalidInput;
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // force on the robot, world [N]
  Eigen::Vector3d f_C = Eigen::Vector3d::Zero();  // [f_b, f_t, f_n] [N]
  Eigen::Vector2d S_z = Eigen::Vector2d::Zero();  // ZMP slack used (QP2 only) [m]
  double cost = 0.0;                              // f_b^2 + f_t^2 + kappa f_n^2 [N^2]
  int qp_iterations = 0;                          // active-set changes (0 for closed forms)
  const char* invalid_field = nullptr;            // on InvalidInput: which input (static)
};

/// Input checks that never throw (for real-time use). Each returns nullptr if valid, else
/// the name of the offending field (a static string such as "ContactCandidate.mu").
const char* checkHandDef(const HandDef& def);
const char* checkComState(const ComState& com);
/// p_z > 0, R_CW a rotation (orthonormal to 1e-6, det +1), mu > 0, fn_max > 0, all finite.
const char* checkContact(const ContactCandidate& contact);
/// Finite, with lo <= hi.
const char* checkSlackBox(const SlackBox& box);
/// All of the above for one QP1 call, plus a finite dZ.
const char* checkHandInputs(const HandDef& def, const ComState& com, const Eigen::Vector2d& dZ,
                            const ContactCandidate& contact);

}  // namespace pushsim::control
