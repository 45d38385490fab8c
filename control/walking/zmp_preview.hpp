#pragma once
// ZMP preview control with integral action (Kajita 2003, after Katayama 1985): the CoM
// motion whose cart-table ZMP follows a reference known N_L samples ahead. Thesis eqs.
// 4.8-4.10; the working form is CONTROL_NOTES sec. 5.1.
//
// Per horizontal axis, the cart-table of cart_table.hpp: x_k = [c, cd, cdd] (the CoM's
// position, velocity and acceleration of the model, not of the robot), the jerk u_k held over
// [kT, (k+1)T], the ZMP p_k = C x_k and its error e_k = p_k - p_ref,k. The design works on the
// error and the state increment,
//     X_k = [e_k; x_k - x_{k-1}],
//     X_{k+1} = At X_k + Bt (u_k - u_{k-1}) - [1; 0] (p_ref,k+1 - p_ref,k),
//     At = [[1, C A], [0, A]],      Bt = [C B; B],
// and minimises sum_k Qe e_k^2 + R (u_k - u_{k-1})^2 (Qx = 0). With P = DARE(At, Bt,
// diag(Qe, 0, 0, 0), R), S = R + Bt^T P Bt and Ac = At - Bt K,
//     K = S^-1 Bt^T P At = [Gi, Gx]
//     Gd(j) = -S^-1 Bt^T (Ac^T)^(j-1) P [1 0 0 0]^T,        j = 1..N_L.
// The optimal increment, summed over the steps, is the law that runs here (Kajita's form):
//     u_k = -Gi E_k - Gx x_k - sum_{j=1..N_L} Gd(j) p_ref,k+j,     E_k = E_{k-1} + e_k.
// Cutting the preview at N_L drops the increments p_ref,k+j - p_ref,k+j-1 beyond the window,
// i.e. it takes the reference as held at its last previewed value. The gains depend only on
// (z_c, T, Qe, R, N_L, g), so they are designed once.
//
// Summing fixes the law only up to a constant, which sits in the integrator E: it must match
// how the motion starts. The infinite-preview law is translation invariant,
// Gx(1) + sum_{j>=1} Gd(j) = 0 exactly. (Proof: with e2 = [0 1 0 0]^T, the increment of c,
// Q e2 = 0, so the DARE in the form P = Ac^T P At + Q gives P e2 = Ac^T w for w = P At e2; and
// (At - I) e2 = [1 0 0 0]^T, so (I - Ac^T) w = P [1 0 0 0]^T and
// sum_j Gd(j) = -S^-1 Bt^T w = -K e2 = -Gx(1).) The cut sum is not: a CoM at rest on its
// reference p with E = 0 gets the jerk Gd_tail p, where
//     Gd_tail = sum_{j>N_L} Gd(j) = -Gx(1) - sum_{j<=N_L} Gd(j) = -S^-1 Bt^T (Ac^T)^N_L w,
// -252 1/s^3 at T = 5 ms, N_L = 320, z_c = 0.78 m (against Gx(1) = 71937): 25 m/s^3 for a CoM
// 0.1 m from the origin, a ZMP excursion of about a centimetre while the integrator works it
// off (14.5 cm at 1.3 m, tests). The start at rest therefore sets E = (Gd_tail / Gi) p
// (initialZmpPreviewState), which is where the incremental law started at rest would hold it;
// from there the law is the incremental one, and a CoM at rest on its reference stays at rest
// anywhere.
//
// Why integral action: the cost weighs the change of the jerk, not the jerk, so the optimum
// is a law on increments; summed over the steps, the error sum becomes an integrator state of
// the law, and an equilibrium of the closed loop, where that sum stops changing, needs e = 0.
// A constant disturbance of the cart (a bias in the jerk, a CoM pushed off the model) is
// absorbed by the sum instead of leaving a steady ZMP offset.
//
// The state is the controller's own: the model's cart state per axis, the jerk of the current
// period and the integrator. As in Kajita 2003, the preview runs on its model, and a walking
// controller reads the model's CoM (zmpPreviewReferenceAt) as the reference of its
// stabilizer; resetting x_W from a measured CoM is the caller's decision.
#include <Eigen/Core>
#include <string>

#include "control/lqr/dare.hpp"
#include "control/walking/cart_table.hpp"

namespace pushsim::control {

/// Parameters of one preview design. Set com_height; the rest have defaults.
struct ZmpPreviewDef {
  double com_height = 0.0;       // z_c, CoM height above the ground [m]; required, > 0
  double period = 0.005;         // T, the preview step [s]
  // N_L, reference samples previewed beyond the current one: 1.6 s at T = 5 ms. Set it again
  // when changing T (previewSamplesFor); gains.preview_tail_ratio shows what is cut off.
  int preview_samples = 320;
  double zmp_error_weight = 1.0;     // Qe on e_k^2 [1/m^2]
  double jerk_change_weight = 1e-6;  // R on (u_k - u_{k-1})^2 [s^6/m^2]
  double gravity = 9.81;             // g [m/s^2]
  DareDef riccati;                   // the DARE solver's settings
};

ZmpPreviewDef defaultZmpPreviewDef();

/// round(horizon / period): the N_L that previews `horizon` [s] at the step `period` [s].
/// @throws std::invalid_argument unless both are finite and > 0 and the ratio is below 1e6.
int previewSamplesFor(double horizon, double period);

/// @throws std::invalid_argument naming the field (e.g. "ZmpPreviewDef.com_height") unless
///   com_height, period, the weights and gravity are finite and > 0 and
///   1 <= preview_samples <= 1000000.
void validateZmpPreviewDef(const ZmpPreviewDef& def);

enum class ZmpPreviewStatus {
  Ok,
  RiccatiFailed,  // the DARE of the augmented system has no usable solution (see dare)
};

const char* toString(ZmpPreviewStatus status);

/// One preview design, as data. Valid for stepping only when status == Ok.
struct ZmpPreviewGains {
  ZmpPreviewStatus status = ZmpPreviewStatus::RiccatiFailed;
  std::string message;               // why it failed; empty when Ok
  ZmpPreviewDef def;                 // the parameters it was designed for
  CartTable model;                   // the per-axis cart-table (A, B, C)
  Eigen::Matrix4d A_aug = Eigen::Matrix4d::Zero();  // At
  Eigen::Vector4d B_aug = Eigen::Vector4d::Zero();  // Bt
  DareResult dare;                   // P, K = [Gi, Gx], residual, spectral radius
  double Gi = 0.0;                   // on the summed error [1/s^3]
  Eigen::RowVector3d Gx = Eigen::RowVector3d::Zero();  // on [c, cd, cdd] [1/s^3, 1/s^2, 1/s]
  Eigen::VectorXd Gd;                // Gd(j) at index j - 1, j = 1..N_L [1/s^3]
  // sum_{j>N_L} Gd(j), what the window cuts off; sets the starting integrator [1/s^3]
  double Gd_tail = 0.0;
  double spectral_radius = 0.0;      // of At - Bt K (< 1 when Ok)
  // |Gd(N_L)| / max_j |Gd(j)|: how much of the preview the window cuts off
  double preview_tail_ratio = 0.0;
};

/// Designs the gains: the cart-table, the augmented system, its DARE and the N_L preview
/// gains. A DARE that fails is reported in status and message, with the DARE's own result.
/// @throws std::invalid_argument from validateZmpPreviewDef, or from solveDare for invalid
///   `riccati` settings.
ZmpPreviewGains designZmpPreview(const ZmpPreviewDef& def);

/// The controller's state for both axes; column 0 is world x, column 1 world y. It describes
/// the current period [kT, (k+1)T]: the state at its start and the jerk held over it.
struct ZmpPreviewState {
  // [c; cd; cdd] per axis at kT [m, m/s, m/s^2]
  Eigen::Matrix<double, 3, 2> x_W = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector2d jerk_W = Eigen::Vector2d::Zero();     // u_k per axis [m/s^3]
  // the integrator E_k per axis: its start value plus sum_{i<=k} e_i [m]
  Eigen::Vector2d error_sum = Eigen::Vector2d::Zero();
};

/// A CoM at rest at p_WCom [m] (horizontal, world): the state after a period at rest, so the
/// first step starts from p_WCom, with the integrator at (Gd_tail / Gi) p_WCom, where the
/// law holds a CoM at rest on a reference equal to p_WCom (see above).
/// @throws std::invalid_argument if gains.status != Ok.
ZmpPreviewState initialZmpPreviewState(const ZmpPreviewGains& gains, const Eigen::Vector2d& p_WCom);

/// One preview step of period T. Advances the state to the end of the current period (sample
/// k + 1, which becomes the new k), adds the error there and sets the jerk of the new period:
///     E_k = E_{k-1} + e_k,   u_k = -Gi E_k - Gx x_k - sum_{j=1..N_L} Gd(j) p_ref,k+j.
/// p_ref_W: 2 x (N_L + 1), column j the reference ZMP at sample k + j (world x, y) [m];
/// column 0 enters the error, columns 1..N_L the preview. Does not allocate.
/// @returns the jerk of the new period per axis [m/s^3] (also in state.jerk_W).
/// @throws std::invalid_argument if gains.status != Ok or p_ref_W has not N_L + 1 columns.
Eigen::Vector2d stepZmpPreview(const ZmpPreviewGains& gains, ZmpPreviewState& state,
                               const Eigen::Ref<const Eigen::Matrix2Xd>& p_ref_W);

/// The model's CoM and ZMP in the world's horizontal plane at one instant.
struct ComZmp2 {
  Eigen::Vector2d p_WCom = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector2d v_WCom = Eigen::Vector2d::Zero();  // [m/s]
  Eigen::Vector2d a_WCom = Eigen::Vector2d::Zero();  // [m/s^2]
  Eigen::Vector2d p_WZmp = Eigen::Vector2d::Zero();  // cart-table ZMP c - (z_c / g) cdd [m]
};

/// The model's CoM and ZMP at tau [s] into the current period: the exact cubic of constant
/// jerk (cartTableStateAt), so position, velocity and acceleration are continuous across
/// steps. tau is clamped to [0, T] so that a caller's clock rounding cannot extrapolate.
/// Does not allocate.
ComZmp2 zmpPreviewReferenceAt(const ZmpPreviewGains& gains, const ZmpPreviewState& state,
                              double tau);

}  // namespace pushsim::control
