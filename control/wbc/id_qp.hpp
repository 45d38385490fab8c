#pragma once
// Whole-body inverse dynamics as one QP per control tick (thesis sec. 5.4.2: "an
// optimization-based whole-body inverse dynamics controller formulated as a QP"; the form of
// Herzog 2016 / Feng 2015 / TSID written out in CONTROL_NOTES §5.3; docs/id_qp.md).
//
// Decision variables, for the c standing soles (c = 1 or 2, left before right):
//     x = [qdd (nv);  f~_1 (6);  ...;  f~_c (6)],     f_i = W f~_i,  W = m g  [N]
// qdd in the layout of v (model.hpp) [m/s^2, rad/s^2]; f_i the wrench (f; n) the ground
// exerts on sole i at its origin, world axes (contact.hpp), measured in units of the robot's
// weight so that the QP's variables are all O(1).
//
// Equalities (n_eq = 6 + 6c):
//     M_b qdd + h_b = sum_i J_i,b^T f_i              the 6 floating-base rows of eq. 3.1
//     J_i qdd + Jdot_i v = -k_s J_i v                each standing sole held (eq. 3.4; k_s =
//                                                    stance_damping, 0 by default)
// Torques are not variables: the joint rows of eq. 3.1 give them,
//     tau = M_j qdd + h_j - sum_i J_i,j^T f_i,
// so every inequality on tau is a row linear in x.
// Inequalities (n_in = 11c + 2 nj):
//     each standing sole: min normal force, CoP inside the sole shrunk by the margin, friction
//     pyramid, torsion (sole_wrench.hpp; 11 rows)
//     each joint: -e_j <= tau_j <= e_j, e_j = effort_fraction * URDF effort (2 rows)
// Bounds (with limit_braking > 0): each joint's qdd within jointStopBounds() of its URDF stops
//     (joint_stop_bounds.hpp), so that it can still stop before them. If the bounds leave the
//     QP infeasible (a standing leg at a stop, or braking beyond the efforts), it is solved once
//     more without them (IdQpResult::limits_relaxed).
// Cost, 1/2 x'Hx + g'x = 1/2 sum_t w_t |J_t qdd + Jdot_t v - a_t*|^2 + regularization:
//     a_t* = a_ref + Kd (v_ref - v_t) + Kp (x_ref (-) x_t)     (the PD of each task)
//   - CoM (3):            J_Com, Jdot v = dA_G_v.head(3) / m           [m/s^2]
//   - swing sole (6):     single support only; (linear; angular) of the LocalWorldAligned
//                         frame Jacobian, errors p_ref - p and log(R_ref R^T)
//   - base orientation (3): w_WB = R_WB w_B, so J = R_WB on v[3:6] and Jdot v = 0
//   - torso orientation (3): optional (IdQpFrames::torso), angular rows of its frame
//   - hand position (3):  optional (IdQpFrames::hand, switched on per tick by
//                         IdQpReferences::hand_active), linear rows of its frame; on the
//                         arm's joints only with IdQpReferences::hand_arm_only
//   - hand attitude (3):  optional, the same frame's angular rows (switched on by
//                         IdQpReferences::hand_rotation_active) on the arm's joints only
//                         (IdQpFrames::hand_trunk: the palm is turned by the wrist and the
//                         arm, never by rolling the trunk), error log(R_ref R^T): the
//                         palm turned to face the wall, so that it and not an edge of the
//                         hand touches it (docs/hand.md sec. 12)
//   - posture (nj):       joint accelerations towards q_posture
//   - regularization:     qdd_regularization |qdd|^2 + wrench_regularization * the
//                         contact-force distribution cost of each sole (sole_wrench.hpp) in
//                         units of the weight: H positive definite, and in double support the
//                         split of the feed-forward QP (feedforward_torque.hpp).
// Orientation errors are rotation vectors in world axes, log(R_ref R^T) (so3.hpp).
//
// Warm start: the active set of the last solve, when it was in the same support state.
// Memory: IdQpWorkspace and IdQpResult are sized once; solveIdQp never allocates, never throws,
// never prints.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "control/model/data.hpp"
#include "control/model/model.hpp"
#include "control/model/spatial.hpp"
#include "control/qp/qp_problem.hpp"
#include "control/qp/qp_solver.hpp"
#include "control/walking/feedforward_torque.hpp"
#include "control/walking/sole_wrench.hpp"
#include "control/walking/support_state.hpp"
#include "control/walking/whole_body_ik.hpp"

namespace pushsim::control {

/// Weight and PD gains of one task: a* = a_ref + kd (v_ref - v) + kp (x_ref (-) x).
struct IdQpTask {
  double weight = 0.0;  // w of |J qdd + Jdot v - a*|^2, relative to the other tasks [-]
  double kp = 0.0;      // [1/s^2]
  double kd = 0.0;      // [1/s]
};

/// The ID-QP's parameters. Start from defaultIdQpDef() and validate with validateIdQpDef().
struct IdQpDef {
  // tasks: critically damped PDs (kd = 2 sqrt(kp)); the CoM and the swing sole dominate
  IdQpTask com{10.0, 50.0, 14.1};       // omega 7 rad/s
  IdQpTask swing{10.0, 400.0, 40.0};    // omega 20 rad/s, same gains on position and rotation
  IdQpTask base{1.0, 100.0, 20.0};      // pelvis orientation, omega 10 rad/s
  IdQpTask torso{1.0, 100.0, 20.0};     // only with a torso frame
  IdQpTask hand{1.0, 100.0, 20.0};      // only with a hand frame and hand_active
  IdQpTask hand_rotation{1.0, 100.0, 20.0};  // the hand frame's attitude, only with
                                             // hand_rotation_active
  IdQpTask posture{1e-4, 25.0, 10.0};   // joints, omega 5 rad/s; weak: it only fills the
                                        // redundancy the other tasks leave (its 31 rows at
                                        // 0.01 cost 13 % of a CoM command on one foot, at
                                        // 1e-4 0.2 %; docs/id_qp.md)
  // per joint, the posture weight for that joint instead of posture.weight (nj entries, NaN:
  // posture.weight); empty: posture.weight for every joint. A walking controller holds the
  // arms with it, which otherwise swing freely in the redundancy (docs/hand.md sec. 10)
  Eigen::VectorXd posture_joint_weight;
  // regularization: keeps H positive definite; small so that the tasks dominate
  double qdd_regularization = 1e-6;     // weight of |qdd|^2 [-]
  double wrench_regularization = 1e-4;  // weight of each sole's distribution cost, forces in
                                        // units of the robot's weight m g [-]
  // what each standing sole can take (rows) and how the load is split (cost); min_force
  // keeps a standing sole loaded so that its contact stays what the QP assumes
  ContactForceDistributionDef contact{1.0, 1e-4, 0.05, 20.0, 0.01, 0.7};
  // |n_z| <= torsion f_z at the sole origin [m]: (2/3) mu R of a uniformly loaded disc of
  // radius R = 0.045 m (inside the 0.10 m wide sole) with mu = 0.7
  double torsion = 0.02;
  double effort_fraction = 1.0;  // |tau_j| <= effort_fraction * URDF effort limit [-]
  double stance_damping = 0.0;   // k_s: standing soles accelerate as -k_s (their velocity)
                                 // [1/s]; 0 is the rigid contact of eq. 3.4
  // joint stops: the deceleration [rad/s^2] with which every joint must remain able to stop
  // before its URDF limits, looking one step of limit_step [s] (the control period) ahead;
  // 0: no bounds, the stops left to the simulator's constraint
  double limit_braking = 0.0;
  double limit_step = 1e-3;
  QpSettings qp = defaultQpSettings();
};

IdQpDef defaultIdQpDef();

/// @throws std::invalid_argument naming the field ("com.weight", "contact: ... cop_length",
///   "qp: ...") if a weight or gain is negative or not finite, a regularization, the torsion
///   radius, the effort fraction or the limit step is not > 0, limit_braking is negative, or
///   the embedded contact / QP settings are bad.
void validateIdQpDef(const IdQpDef& def);

/// Frame names of the tasks. Empty torso / hand: no such task.
struct IdQpFrames {
  std::string left_sole = "l_sole";
  std::string right_sole = "r_sole";
  std::string torso;  // the humanoid's is "chest"
  std::string hand;   // e.g. "l_palm" for the hand-contact reach
  // the frame the hand's arm hangs from (the humanoid's "chest"); with it, the hand's attitude
  // task moves only the arm's joints between it and the hand. Empty: every joint
  std::string hand_trunk;
};

/// The immutable part: frames, sole rectangles, effort limits. Build once per robot.
struct IdQpModel {
  FeedforwardModel feet;      // sole frames (left, right), rectangles and centres
  int torso_frame = -1;       // Model::frames index, -1: no torso task
  int hand_frame = -1;        // -1: no hand task
  // per v index, 1 if the hand's attitude task may move it (the arm's joints with a hand
  // trunk frame; all with none); empty without a hand frame
  Eigen::VectorXd hand_attitude_dofs;
  Eigen::VectorXd effort;     // URDF effort limits, nj [N m]
  Eigen::VectorXd q_min, q_max;  // URDF joint stops, nj (+-infinity: continuous) [rad]
  double weight = 0.0;        // m g, the unit of the wrench variables [N]
  int nq = 0, nv = 0, nj = 0;
};

/// @param soles the left and right sole rectangles in their frames [m] (for a walking
///   controller, those of its FeedforwardModel).
/// @throws std::invalid_argument naming a frame the model does not have, an empty sole
///   rectangle, or a joint without an effort limit > 0.
IdQpModel makeIdQpModel(const Model& model, const IdQpFrames& frames, const SoleRectangle& left_sole,
                        const SoleRectangle& right_sole);

/// The checks of validateIdQpDef, plus: the margin leaves something of each sole.
void validateIdQpDef(const IdQpDef& def, const IdQpModel& idm);

/// Task references at one tick.
struct IdQpReferences {
  // CoM, both sole poses (the swing sole's is used in single support), base orientation:
  // what the walking layers produce (walking_targets.hpp)
  WholeBodyTargets targets;
  Eigen::Quaterniond quat_WTorso = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_WTorso = Eigen::Vector3d::Zero();   // world axes [rad/s]
  Eigen::Vector3d dw_WTorso = Eigen::Vector3d::Zero();  // [rad/s^2]
  // the torso task's weight this tick instead of IdQpDef::torso.weight, NaN: the def's (a
  // walking controller holds the chest upright only while a hand reaches or pushes)
  double torso_weight = std::numeric_limits<double>::quiet_NaN();
  bool hand_active = false;                             // off by default
  Eigen::Vector3d p_WHand = Eigen::Vector3d::Zero();    // [m]
  Eigen::Vector3d v_WHand = Eigen::Vector3d::Zero();    // [m/s]
  Eigen::Vector3d a_WHand = Eigen::Vector3d::Zero();    // [m/s^2]
  // the position task on the arm's joints only (IdQpFrames::hand_trunk's chain, as the attitude
  // task): the body's accelerations are not asked to move the palm (a palm held out to the wall
  // while walking, docs/hand.md sec. 16); false: every joint
  bool hand_arm_only = false;
  // the hand frame's attitude task, off by default (with a hand frame only)
  bool hand_rotation_active = false;
  // only the hand frame's z axis (a palm's normal) towards quat_WHand's: the rows are those of
  // the angular acceleration off that axis, so the twist about it is free [-]
  bool hand_normal_only = false;
  Eigen::Quaterniond quat_WHand = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_WHand = Eigen::Vector3d::Zero();   // world axes [rad/s]
  Eigen::Vector3d dw_WHand = Eigen::Vector3d::Zero();  // [rad/s^2]
  // a force the wall exerts on the hand (IdQpFrames::hand), known and in the dynamics: every
  // h below is h - J_hand^T f, so the torques are those that make the wall push with f while
  // the tasks are met (the thesis' stated future work; eq. 5.21 adds J^T f outside) [N]
  Eigen::Vector3d f_WHand = Eigen::Vector3d::Zero();
  Eigen::VectorXd q_posture;  // nj joint angles [rad]
  Eigen::VectorXd v_posture;  // nj [rad/s]
  Eigen::VectorXd a_posture;  // nj [rad/s^2]
};

/// References that hold the robot where it is at q: soles, CoM, base, torso and hand at
/// their poses, every rate zero, the posture q's joints. Allocates (set-up, tests).
/// @throws std::invalid_argument if q.size() != nq.
IdQpReferences holdReferences(const Model& model, const IdQpModel& idm, const Eigen::VectorXd& q);

/// Number of standing soles -> QP sizes.
QpDims idQpDims(const IdQpModel& idm, int standing_soles);

/// Scratch and warm start, sized once for (model, idm).
struct IdQpWorkspace {
  IdQpWorkspace(const Model& model, const IdQpModel& idm);
  Data data;
  Eigen::MatrixXd J_sole[2];   // 6 x nv LocalWorldAligned sole Jacobians
  Vector6d Jdot_v_sole[2];     // their drifts [m/s^2; rad/s^2]
  Eigen::MatrixXd J_frame;     // 6 x nv scratch (torso, hand)
  Eigen::MatrixXd T;           // kIdQpTaskRows x nv stacked task Jacobians
  Eigen::MatrixXd TW;          // diag(task_weight) T
  Eigen::VectorXd task_rhs;    // a* - Jdot v per task row
  Eigen::VectorXd task_weight; // per task row (0: task off)
  Eigen::VectorXd task_residual;  // T qdd - task_rhs at the solution
  Eigen::VectorXd a_posture;   // nj commanded joint accelerations of the posture task
  Eigen::VectorXd h;           // nv: the bias forces less the known hand force's J^T f
  QpProblem qp[2];             // one standing sole, two
  QpWorkspace qp_ws;           // sized for two
  QpResult qp_result[3];       // per SupportState (Double, Left, Right): its warm start
  int last_support = -1;       // SupportState of the last successful solve, -1: cold
  long solves = 0;             // counters, never reset by the solve
  long failures = 0;           // solves whose status was not Ok
  long limit_relaxations = 0;  // solves the joint-stop bounds left infeasible
};

/// Rows of IdQpWorkspace::T: CoM 0-2, swing sole 3-8, base 9-11, torso 12-14, hand 15-17,
/// hand attitude 18-20.
constexpr int kIdQpTaskRows = 21;

/// The next solve starts cold (no active set).
void resetIdQpWarmStart(IdQpWorkspace& ws);

enum class IdQpStatus {
  Ok,             // optimal; every output meets every constraint
  Infeasible,     // no (qdd, f) meets the constraints: outputs are the QP's last iterate
  MaxIterations,  // the QP's budget ran out: outputs are its last iterate
  Failed,         // the QP refused its data (not positive definite, non-finite): outputs zero
  InvalidInput,   // wrong sizes or non-finite q, v, references: outputs zero
};

const char* toString(IdQpStatus status);

/// Each task's residual |J qdd + Jdot v - a*| at the solution; 0 for a task that is off.
struct IdQpResiduals {
  double com = 0.0;      // [m/s^2]
  double swing = 0.0;    // [m/s^2, rad/s^2] (6D norm)
  double base = 0.0;     // [rad/s^2]
  double torso = 0.0;    // [rad/s^2]
  double hand = 0.0;     // [m/s^2]
  double hand_rotation = 0.0;  // [rad/s^2]
  double posture = 0.0;  // [rad/s^2] (nj norm)
};

/// The outcome of one tick, sized once by makeIdQpResult().
struct IdQpResult {
  IdQpStatus status = IdQpStatus::InvalidInput;
  QpStatus qp_status = QpStatus::InvalidInput;
  SupportState support = SupportState::Double;
  Eigen::VectorXd tau;  // nj joint torques [N m]
  Eigen::VectorXd qdd;  // nv generalized accelerations [m/s^2, rad/s^2]
  Vector6d wrench[2] = {Vector6d::Zero(), Vector6d::Zero()};  // (f; n) at each sole origin,
                                                              // world axes; zero if it swings
  Eigen::Vector2d p_SCop[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // CoP in
                                                              // the sole frame [m]; NaN if it swings
  Eigen::Vector3d a_WCom_cmd = Eigen::Vector3d::Zero();  // the CoM task's a* [m/s^2]
  IdQpResiduals residual;
  int iterations = 0;       // QP active-set changes
  int n_active = 0;         // active inequality rows and bounds at the solution
  int warm_rows_kept = 0;   // warm-start rows that survived
  bool warm_started = false;
  int n_limits_active = 0;  // joint-stop bounds active at the solution
  bool limits_relaxed = false;  // the bounds made the QP infeasible: solved without them
  double objective = 0.0;   // the QP's cost at x
};

IdQpResult makeIdQpResult(const Model& model);

/// One tick: the accelerations, wrenches and torques for the measured state (q, v), the
/// soles standing in `support` and the references. No allocation, no throw.
/// @pre def validated (validateIdQpDef(def, idm)); ws and result built for this model.
IdQpStatus solveIdQp(const Model& model, const IdQpModel& idm, const IdQpDef& def,
                     IdQpWorkspace& ws, SupportState support, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& v, const IdQpReferences& refs, IdQpResult& result);

}  // namespace pushsim::control
