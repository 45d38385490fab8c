#pragma once
// The MPC of the CoM and the footsteps (thesis sec. 5.3.1, stage 1 of Algorithm 1): Herdt et
// al. 2010, "Online walking motion generation with automatic footstep placement", with the
// thesis' slack on the ZMP bounds (eq. 5.10). The working form is CONTROL_NOTES sec. 5.2.
//
// Model, per horizontal axis a in {x, y}: the cart-table of cart_table.hpp, the state
// x = [c, cd, cdd] (the CoM's position, velocity and acceleration), the jerk u_k held over the
// period [kT, (k+1)T], the ZMP z = c - (z_c / g) cdd (eq. 4.3). Condensed over the samples
// i = 1..N (rows), jerks j = 1..i (columns), n = i - j:
//     C  = Ps x0 + Pu U,    Ps(i) = [1, iT, i^2 T^2/2],          Pu(i,j) = (1 + 3n + 3n^2) T^3/6
//     Cd = Pvs x0 + Pvu U,  Pvs(i) = [0, 1, iT],                 Pvu(i,j) = (1 + 2n) T^2/2
//     Cdd = Pas x0 + Pau U, Pas(i) = [0, 0, 1],                  Pau(i,j) = T
//     Z  = Pzs x0 + Pzu U,  Pzs = Ps - (z_c/g) Pas,              Pzu = Pu - (z_c/g) Pau
//
// Decision vector (n = 2 (N + M) + 2 N, M = def.max_steps):
//     [Ux (N), Fx (M), Uy (N), Fy (M), sigma_x,1, sigma_y,1, ..., sigma_x,N, sigma_y,N]
// the jerks, the landing positions of the previewed steps (their yaws come from the plan) and
// the slack of every sample, scaled: sigma = sqrt(w_S) S, so that the slack's block of the
// Hessian is the identity whatever w_S (a huge w_S, nearly hard bounds, keeps H well
// conditioned). Cost (the x and y parts are identical in form and decoupled):
//     alpha/2 |Cd - v_ref|^2 + beta/2 |Z - Zc|^2 + gamma/2 |U|^2 + w_S/2 |S|^2
// where Zc(i) is the centre of the support rectangle of sample i's foot (linear in that foot's
// position, since its yaw is known). Constraints, all linear:
//  - eq. 5.10, ZMP + slack inside the conservative support rectangle (the sole's CoP rectangle
//    with its half-sizes scaled by support_scale about its centre), rotated by the foot's yaw:
//    4 rows per sample in the jerks, the foot's position and S_i;
//  - S_i = 0 for the first N_D samples (the time the hand needs to reach the wall);
//  - each previewed step inside the kinematic reach polygon of footstep_checks.hpp, in the
//    frame of its previous foot, mirrored for its side (4 rows, linear in both positions);
//  - each previewed step at least wall_clearance from the wall's face (1 row);
//  - added here, not in Herdt 2010 (def.capture_constraint): the DCM xi = c + cd / w at sample N
//    inside the last support foot's sole or the reach of the next step from it, in a box in
//    that foot's frame, and at least wall_clearance from the wall (5 rows). Pzu is invertible,
//    so without a terminal condition every ZMP trajectory is feasible: the plan may let the CoM
//    diverge inside the horizon, N_D = N could never be infeasible, and the slack would only
//    trade cost against cost. With it, slack is what the steps cannot do: it must be non-zero
//    when the steps cannot capture the CoM.
// A quadratic penalty is not exact: where a bound binds, S = lambda / w_S is small but not zero
// (at most 0.4 um in steady walking at w_S = 1e6, 5 um while starting from rest, against
// centimetres when the steps cannot capture); judge "slack needed" with a threshold (the
// tests and the benchmark use 1 mm).
//
// Fixed quantities stay in the decision vector so that every size is fixed at creation: a
// step slot beyond num_steps, a frozen step and a slack with i <= N_D are substituted by their
// value in the cost and the rows, which leaves the variable decoupled (its own unit
// diagonal, zero gradient, zero columns) at zero; the result reports the value.
//
// Solving: H = blkdiag(H_a, H_a, I) with H_a the (N + M)-square block of one axis, so its
// factor is assembled from H_a's (solveQpFactored) instead of factorizing the 68-square H.
// When every foot in the rows has the same yaw theta, the problem is solved in the frame turned
// by theta (it is rotation invariant: norms in the cost, geometry in the rows) and the plan
// turned back. When then no row mixes the axes (every yaw 0 there, the wall facing along an
// axis: a straight walk along any heading beside a wall along it) the QP is solved as its two
// axis QPs of 2 N + M variables each, about a quarter of the work each; otherwise (turning or
// splayed steps) as one QP. The warm start is the last active set, the ZMP rows moved
// back by the periods elapsed since the last solve (from input.t) and the step rows following
// their step's id.
//
// Schedule: input.support(i - 1) says which foot carries sample i (time iT after x0): one of the
// two soles where they stand now (kMpcLeftSole, kMpcRightSole) or previewed step j >= 0. The
// MPC takes any assignment; setWalkingSchedule() writes the convention of this project: a
// sample belongs to the foot that bears the weight at that instant, and in a double support
// the weight passes to the landing foot at the *end* of the double support. With the thesis'
// timing (double support 0.1 s = T) the ZMP therefore moves from foot to foot within the
// double support, while both feet are down; assigning the double support to the landing foot
// instead would move it during the last period of the swing, with the landing foot in the air.
//
// Memory: makeFootstepMpcWorkspace() sizes everything once; solveFootstepMpc() never
// allocates, never throws and never prints. Failures are statuses in the result.
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "control/qp/qp_solver.hpp"
#include "control/walking/cart_table.hpp"
#include "control/walking/footstep_checks.hpp"
#include "control/walking/sole_pose.hpp"
#include "control/walking/zmp_preview.hpp"

namespace pushsim::control {

/// input.support entries other than a previewed step index j >= 0: the soles as they stand.
inline constexpr int kMpcLeftSole = -1;
inline constexpr int kMpcRightSole = -2;
/// Both soles where they stand (standing, or the double supports before the first step and
/// after the last): the ZMP box in the frame midway between them whose x range is the two
/// soles' ranges scaled by double_support_scale (their intersection) and whose y range is the
/// segment between the soles' centres scaled by double_support_scale about its middle, so that
/// each foot keeps a share of the load. As the last sample's support, the terminal capture box
/// is that same box: the DCM where the ZMP can hold it for good without a step.
inline constexpr int kMpcBothSoles = -3;
/// Both feet once previewed step j has landed, j standing beside the foot it was placed from
/// (its reach_from: a sole or an earlier step), as in the double support after a walk's last
/// step: the box in the frame of their mean heading whose x range is a sole's (scaled by
/// double_support_scale) about their midpoint and whose y range runs from the right foot's
/// scaled edge to the left one's, linear in both positions, so the MPC places the last step
/// with the stance it closes in view.
inline constexpr int mpcBothAfterStep(int j) { return -100 - j; }
/// kMpcLeftSole or kMpcRightSole.
inline int mpcSole(Side side) { return side == Side::Left ? kMpcLeftSole : kMpcRightSole; }

/// Parameters of one MPC. The defaults are the thesis' (sec. 5.4: horizon 1.6 s at 0.1 s, CoM
/// height 0.78 m, footsteps 0.35 m from the wall, the foot scaled by 0.1) and our humanoid's
/// sole; the weights are discussed in docs/mpc.md.
struct FootstepMpcDef {
  int samples = 16;          // N, samples in the horizon
  double period = 0.1;       // T, the sample period [s]
  double com_height = 0.78;  // z_c, CoM height above the ground [m]
  double gravity = 9.81;     // g [m/s^2]
  int max_steps = 2;         // M, previewed steps the workspace has room for (m <= M)
  double velocity_weight = 1.0;  // alpha on (cd - v_ref)^2 per sample [s^2/m^2], >= 0
  double zmp_weight = 1.0;       // beta on (z - support centre)^2 per sample [1/m^2], > 0
  double jerk_weight = 1e-5;     // gamma on u^2 per sample [s^6/m^2], > 0
  double slack_weight = 1e6;     // w_S on S^2 per sample and axis [1/m^2], > 0
  SoleRectangle support;         // the sole's CoP rectangle, sole frame [m]
  double support_scale = 0.1;    // in (0, 1]: the rectangle's half-sizes are scaled by it about
                                 // its centre (the conservative bounds of eq. 5.10) [-]
  double double_support_scale = 0.8;  // in (0, 1]: the same for the kMpcBothSoles box [-]
  // w_F on |F_j - F_ref,j|^2 per previewed step [1/m^2], >= 0: a pull of each step towards a
  // reference position (a nominal footstep plan); 0 is Herdt 2010, where the steps follow from
  // the velocity reference alone
  double step_weight = 0.0;
  StepReachDef reach;            // where a step may land from its previous foot
  double wall_clearance = 0.35;  // least distance of a step's sole origin from the wall [m]
  // terminal capturability (not in Herdt 2010; see the header): the DCM at sample N lies
  // where the last support foot stands or where the next step can land from it, and keeps the
  // wall clearance. Without it every ZMP trajectory is feasible (Pzu is invertible), so the
  // plan may let the CoM diverge inside the horizon and the slack only trades cost
  bool capture_constraint = true;
  QpSettings qp;                 // the QP solver's settings
};

FootstepMpcDef defaultFootstepMpcDef();

/// @throws std::invalid_argument "FootstepMpcDef.<field>: ..." unless 1 <= samples <= 1000,
///   0 <= max_steps <= 100, period, com_height and gravity are finite and > 0, zmp_weight,
///   jerk_weight and slack_weight are finite and > 0, velocity_weight and step_weight are
///   finite and >= 0, the support rectangle is finite with x_min < x_max and y_min < y_max,
///   0 < support_scale <= 1, 0 < double_support_scale <= 1,
///   the reach is valid (stepReachDefProblems), wall_clearance is finite and >= 0 and the QP
///   settings are valid.
void validateFootstepMpcDef(const FootstepMpcDef& def);

/// One MPC design, as data: the parameters and everything that depends on them alone. It does
/// not change after makeFootstepMpc().
struct FootstepMpc {
  FootstepMpcDef def;
  CartTable model;  // A, B, C per axis
  // the condensed predictions of samples 1..N (header): N x 3 and N x N lower triangular
  Eigen::MatrixXd Ps, Pu, Pvs, Pvu, Pas, Pau, Pzs, Pzu;
  // alpha Pvu' Pvu + beta Pzu' Pzu + gamma I, the jerk block of the Hessian of one axis
  Eigen::MatrixXd H_uu;
  // the DCM xi = c + cd / w, w = sqrt(g / z_c), at sample N: xi = Pxs x0 + Pxu U
  Eigen::RowVector3d Pxs = Eigen::RowVector3d::Zero();
  Eigen::RowVectorXd Pxu;
  double omega = 0.0;  // w [1/s]
  Eigen::Vector2d support_center_S = Eigen::Vector2d::Zero();  // the rectangle's centre [m]
  Eigen::Vector2d support_half_S = Eigen::Vector2d::Zero();    // scaled half-sizes [m]
  int n_variables = 0;     // 2 (N + M) + 2 N
  int n_inequalities = 0;  // 4 N + 5 M + 5
};

/// @throws std::invalid_argument from validateFootstepMpcDef.
FootstepMpc makeFootstepMpc(const FootstepMpcDef& def);

/// Index of a variable in the decision vector (axis 0 = x, 1 = y).
int mpcJerkIndex(const FootstepMpc& mpc, int axis, int k);   // k = 0..N-1
int mpcStepIndex(const FootstepMpc& mpc, int axis, int j);   // j = 0..M-1
int mpcSlackIndex(const FootstepMpc& mpc, int axis, int k);  // k = 0..N-1
/// Index of an inequality row: sample k's 4 ZMP rows (x_lo, x_hi, y_lo, y_hi of the rotated
/// rectangle, edge 0..3), then step j's 4 reach rows and its wall row.
int mpcZmpRow(const FootstepMpc& mpc, int k, int edge);
int mpcReachRow(const FootstepMpc& mpc, int j, int row);  // row 0..3 as in stepReachPolygon
int mpcWallRow(const FootstepMpc& mpc, int j);
/// The terminal capture rows: 4 for the region in the last support's frame (x_lo, x_hi, y_lo,
/// y_hi), row 4 the wall.
int mpcCaptureRow(const FootstepMpc& mpc, int row);

/// A previewed step: a foot that will land and carry the ZMP inside the horizon.
struct FootstepMpcStep {
  Side side = Side::Left;  // the foot that lands
  double yaw = 0.0;        // its heading, from the plan, not optimized [rad]
  // the foot whose frame its reach polygon is written in (the stance foot of its swing):
  // kMpcLeftSole / kMpcRightSole, or a previewed step j' < j
  int reach_from = kMpcLeftSole;
  // the caller's name for the step (e.g. its index in the FootstepPlan), >= 0, or -1: a step
  // with the same id in the next solve inherits this one's active reach and wall rows as its
  // warm start
  int id = -1;
  // where the step would land undisturbed (read when def.step_weight > 0) [m]
  Eigen::Vector2d p_WRef = Eigen::Vector2d::Zero();
};

/// Everything one solve needs. Make it with makeFootstepMpcInput() (which sizes `support` and
/// `steps`) and overwrite the values each period; filling it does not allocate.
struct FootstepMpcInput {
  double t = 0.0;  // time of x0_W [s]; a solve k periods after the last one shifts its
                   // active ZMP rows by k samples for the warm start
  // the measured CoM state [c; cd; cdd] per axis, column 0 world x, column 1 world y
  // [m, m/s, m/s^2]
  Eigen::Matrix<double, 3, 2> x0_W = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector2d v_WComRef = Eigen::Vector2d::Zero();  // reference CoM velocity [m/s]
  SolePose2 sole[2];          // the soles where they stand now, indexed by index(Side)
  Eigen::VectorXi support;    // N entries: the foot carrying sample i = 1..N (header)
  int num_steps = 0;          // m, previewed steps in use, 0 <= m <= max_steps
  std::vector<FootstepMpcStep> steps;  // max_steps entries, the first num_steps used
  std::optional<WallLine> wall;        // the wall's face, if there is one (unit normal)
  int fixed_slack_samples = 0;         // N_D: S_i = 0 for i = 1..N_D, 0 <= N_D <= N
  // the step about to land, fixed to this position [m] (e.g. shortly before touchdown):
  // step 0's position is not optimized and its own reach and wall rows are left out (the
  // caller committed to it); the next step's reach from it remains
  std::optional<Eigen::Vector2d> frozen_first_step_p_W;
  bool warm_start = true;  // false: solve cold, ignoring the last active set
};

/// An input sized for `mpc`: every sample on the left sole, no previewed step, no wall.
FootstepMpcInput makeFootstepMpcInput(const FootstepMpc& mpc);

/// The walking schedule (the convention in the header): the weight on the sole `stance` until
/// t_transfer[0], then on previewed step j from t_transfer[j] [s, after x0] until the next;
/// sample i belongs to the last transfer with t_transfer[j] <= iT (times within 1e-9 T of a
/// sample count as reached). Sets support, num_steps (the transfers inside the horizon, at most
/// max_steps), the sides (alternating, the first the other side of `stance`) and reach_from
/// (each step from the last placement of the other foot). Yaws and ids are left to the caller.
/// Does not allocate. @pre t_transfer is increasing.
void setWalkingSchedule(const FootstepMpc& mpc, Side stance, std::span<const double> t_transfer,
                        FootstepMpcInput& input);

enum class FootstepMpcStatus {
  Optimal,           // the QP's optimum
  Infeasible,        // no jerks, steps and slack satisfy the constraints (e.g. N_D = N)
  MaxIterations,     // the QP ran out of iterations
  NumericalFailure,  // the QP found its Hessian not positive definite or its data invalid
  InvalidInput,      // the input is inconsistent (see invalid_field); nothing was solved
};

/// "optimal", "infeasible", ... (static strings).
const char* toString(FootstepMpcStatus status);

/// The outcome of one solve, as data. Sized once by makeFootstepMpcResult().
struct FootstepMpcResult {
  FootstepMpcStatus status = FootstepMpcStatus::InvalidInput;
  QpStatus qp_status = QpStatus::InvalidInput;
  const char* invalid_field = nullptr;  // on InvalidInput: which input field (static string)
  int iterations = 0;       // QP active-set changes
  int warm_rows_kept = 0;   // warm-start rows that survived into the QP's dual loop
  int n_active = 0;         // active QP rows at the end
  bool separated = false;   // solved as one QP per axis (see FootstepMpcWorkspace)
  double objective = 0.0;   // the QP's objective (the constant part of the cost left out)
  int num_steps = 0;        // m of the input
  // the plan; on a status other than Optimal the last QP iterate (or zero), not a plan
  Eigen::Matrix2Xd jerk_W;    // 2 x N, u_k per axis over [kT, (k+1)T] [m/s^3]
  Eigen::Matrix2Xd p_WStep;   // 2 x M, landing positions (first num_steps valid) [m]
  Eigen::Matrix2Xd slack_W;   // 2 x N, S_i of samples i = 1..N [m]
  double max_slack = 0.0;     // max_i |S_i| (Euclidean per sample) [m]
  // the predictions at samples i = 1..N (column i - 1)
  Eigen::Matrix2Xd p_WCom;    // [m]
  Eigen::Matrix2Xd v_WCom;    // [m/s]
  Eigen::Matrix2Xd a_WCom;    // [m/s^2]
  Eigen::Matrix2Xd p_WZmp;    // cart-table ZMP, without the slack [m]
  // what a 1 kHz loop interpolates within the first period (footstepMpcReferenceAt)
  Eigen::Matrix<double, 3, 2> x0_W = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector2d jerk0_W = Eigen::Vector2d::Zero();  // jerk_W.col(0) [m/s^3]
};

FootstepMpcResult makeFootstepMpcResult(const FootstepMpc& mpc);

/// Scratch of the solver, sized once: the QP, its workspace and result, and the last active
/// set for the warm start. One workspace per MPC instance; not shared by concurrent solves.
struct FootstepMpcWorkspace {
  // the input seen from its feet's common heading, when they share one (see solveFootstepMpc)
  FootstepMpcInput frame_input;
  QpProblem qp;
  QpWorkspace qp_workspace;
  QpResult qp_result;
  // H = blkdiag(H_a, H_a, I): the x and y blocks are equal and the scaled slack's is the
  // identity, so H's factor is assembled from the (N + M)-square factor of H_a alone
  QpHessianFactor axis_factor;  // of H_a
  QpHessianFactor factor;       // of H: blkdiag(J0_a, J0_a, I)
  // When no row mixes the axes (every yaw is 0 and the wall, if any, faces along x or y:
  // straight walking along world x), the QP is two independent QPs, one per axis, of
  // n_a = 2 N + M variables: [U_a, F_a, sigma_a]. Each costs about a quarter of the whole
  // (Goldfarb-Idnani's work grows with n^2 per active row), so they are solved apart and
  // their solutions and multipliers written back into qp_result.
  QpProblem axis_qp[2];
  QpResult axis_qp_result[2];
  QpWorkspace axis_qp_workspace;  // shared by the two
  QpHessianFactor axis_qp_factor; // blkdiag(J0_a, I)
  Eigen::VectorXi row_axis;       // per row of qp: 0 (x), 1 (y), -1 (zero row), 2 (both)
  Eigen::VectorXi row_local;      // per row of qp: its row in axis_qp[row_axis]
  Eigen::MatrixXi axis_rows;      // column a: the rows of qp in axis_qp[a], in order
  int axis_row_count[2] = {0, 0};
  Eigen::VectorXi axis_warm;      // the warm start of one axis QP
  // per axis, per sample: the known part of the ZMP target and the row offsets [m]
  Eigen::VectorXd e_zmp;      // N, Pzs x0 - known support centre, one axis at a time
  Eigen::VectorXd e_vel;      // N, Pvs x0 - v_ref, one axis at a time
  Eigen::VectorXd tmp;        // N
  Eigen::VectorXi warm_ids;   // capacity n: the warm start of the next solve
  Eigen::VectorXi zmp_warm;   // 4 N flags: ZMP rows in the warm start, to hand over in order
  // the last solve's active inequality rows and the step ids they belonged to
  Eigen::VectorXi last_active_rows;  // capacity n
  int last_n_active = 0;
  Eigen::VectorXi last_step_ids;     // M
  double last_t = 0.0;
  bool has_last = false;
};

FootstepMpcWorkspace makeFootstepMpcWorkspace(const FootstepMpc& mpc);

/// Solves one MPC period into `result`. Never throws, never prints, never allocates.
/// @pre workspace and result were made for `mpc` (checked: InvalidInput "workspace"/"result").
void solveFootstepMpc(const FootstepMpc& mpc, const FootstepMpcInput& input,
                      FootstepMpcWorkspace& workspace, FootstepMpcResult& result);

/// The model's CoM and ZMP at tau [s] after the state x0_W when each axis holds the jerk
/// jerk_W [m/s^3]: the exact cubic (cartTableStateAt), so tau = T gives sample 1 of the plan.
/// tau is clamped to [0, T]. Does not allocate.
ComZmp2 footstepMpcStateAt(const FootstepMpc& mpc, const Eigen::Matrix<double, 3, 2>& x0_W,
                           const Eigen::Vector2d& jerk_W, double tau);

/// The plan's CoM and ZMP at tau [s] after its x0_W, anywhere in the horizon: the cubic of the
/// period containing tau from the predicted sample before it. tau is clamped to [0, N T]. For
/// following an older plan when a solve fails. Does not allocate.
/// @pre result holds an Optimal solve of `mpc`.
ComZmp2 footstepMpcPlanAt(const FootstepMpc& mpc, const FootstepMpcResult& result, double tau);

/// The same for the first period of a solved plan (its x0_W and jerk0_W).
ComZmp2 footstepMpcReferenceAt(const FootstepMpc& mpc, const FootstepMpcResult& result,
                               double tau);

}  // namespace pushsim::control
