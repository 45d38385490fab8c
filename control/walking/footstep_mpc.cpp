#include "control/walking/footstep_mpc.hpp"

#include "control/walking/stance_box.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

constexpr int kMaxSamples = 1000;
constexpr int kMaxSteps = 100;

[[noreturn]] void defError(const std::string& field, const std::string& what) {
  throw std::invalid_argument("FootstepMpcDef." + field + ": " + what);
}

void requirePositive(double value, const char* field) {
  if (!(std::isfinite(value) && value > 0.0)) {
    defError(field, "must be finite and > 0, got " + formatNumber(value));
  }
}

void requireNonNegative(double value, const char* field) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    defError(field, "must be finite and >= 0, got " + formatNumber(value));
  }
}

bool finitePose(const SolePose2& X) { return X.p_W.allFinite() && std::isfinite(X.yaw); }

// what carries one sample: a pose that is known, or a previewed step whose position is a
// decision variable, and the ZMP box in its frame (centre and half-sizes)
struct Carrier {
  double yaw = 0.0;                                    // [rad]
  Eigen::Vector2d p_known_W = Eigen::Vector2d::Zero(); // valid when variable < 0 [m]
  int variable = -1;                                   // the step j whose position is free
  Eigen::Vector2d ctr = Eigen::Vector2d::Zero();       // box centre in the carrier's frame [m]
  Eigen::Vector2d half = Eigen::Vector2d::Zero();      // box half-sizes [m]
};

// step j's position is a decision variable: in use and not frozen
bool stepIsFree(const FootstepMpcInput& in, int j) {
  return j < in.num_steps && !(j == 0 && in.frozen_first_step_p_W.has_value());
}

const SolePose2& soleOf(const FootstepMpcInput& in, int ref) {
  return in.sole[ref == kMpcLeftSole ? index(Side::Left) : index(Side::Right)];
}

// the frame B midway between the two standing soles (mean position and heading), and a box in
// B: x the intersection of the two soles' ranges scaled by `scale` about their centres; y with
// `hull` the union of those ranges (for soles side by side at one heading their convex hull,
// the terminal capture region), else the segment between the soles' centres scaled by `scale`
// about its middle (the ZMP bounds of a double support: the ZMP stays between the feet, so
// that each keeps a share (1 - scale) / 2 of the load and neither double-support law runs on a
// foot that has let go)
Carrier bothSoles(const FootstepMpc& mpc, const FootstepMpcInput& in, double scale, bool hull) {
  const StanceBox box = stanceBox(in.sole, mpc.def.support, scale);
  Carrier c;
  c.yaw = box.frame.yaw;
  c.p_known_W = box.frame.p_W;
  double y_lo = box.y_lo, y_hi = box.y_hi;
  if (!hull) {
    const double mid = 0.5 * (box.y_centre[0] + box.y_centre[1]);
    const double h = 0.5 * scale * std::abs(box.y_centre[0] - box.y_centre[1]);
    y_lo = mid - h;
    y_hi = mid + h;
  }
  c.ctr << 0.5 * (box.x_lo + box.x_hi), 0.5 * (y_lo + y_hi);
  c.half << 0.5 * (box.x_hi - box.x_lo), 0.5 * (y_hi - y_lo);
  return c;
}

// the pose of `ref`: a current sole (kMpcLeftSole, kMpcRightSole), both of them
// (kMpcBothSoles) or previewed step j
Carrier carrierOf(const FootstepMpc& mpc, const FootstepMpcInput& in, int ref) {
  if (ref == kMpcBothSoles) return bothSoles(mpc, in, mpc.def.double_support_scale, false);
  Carrier c;
  c.ctr = mpc.support_center_S;
  c.half = mpc.support_half_S;
  if (ref < 0) {
    const SolePose2& X = soleOf(in, ref);
    c.yaw = X.yaw;
    c.p_known_W = X.p_W;
    return c;
  }
  c.yaw = in.steps[static_cast<std::size_t>(ref)].yaw;
  if (stepIsFree(in, ref)) {
    c.variable = ref;
  } else {
    c.p_known_W = *in.frozen_first_step_p_W;
  }
  return c;
}

// A foot in the rows: a decision variable (a free previewed step) or a known position.
struct FootTerm {
  int variable = -1;
  Eigen::Vector2d p_known_W = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  Side side = Side::Left;
};

FootTerm footTerm(const FootstepMpcInput& in, int ref) {
  FootTerm f;
  if (ref < 0) {
    const SolePose2& X = soleOf(in, ref);
    f.p_known_W = X.p_W;
    f.yaw = X.yaw;
    f.side = ref == kMpcLeftSole ? Side::Left : Side::Right;
    return f;
  }
  const FootstepMpcStep& st = in.steps[static_cast<std::size_t>(ref)];
  f.yaw = st.yaw;
  f.side = st.side;
  if (stepIsFree(in, ref)) {
    f.variable = ref;
  } else {
    f.p_known_W = *in.frozen_first_step_p_W;
  }
  return f;
}

// The ZMP box of one sample, in the frame turned by yaw: row e (x_lo, x_hi, y_lo, y_hi) bounds
// the ZMP relative to the row's reference point known[e] + sum_i coef[e][i] F_var[i], and the
// centring target is known_c + sum_i coef_c[i] F_var[i] + R(yaw) ctr. For one foot every
// point is that foot; for both feet after previewed step j (mpcBothAfterStep) the x rows and
// the target take their midpoint and the y rows the right and left foot: linear in both.
struct ZmpSupport {
  double yaw = 0.0;
  Eigen::Vector2d ctr = Eigen::Vector2d::Zero();
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  int var[2] = {-1, -1};
  double coef[4][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
  Eigen::Vector2d known[4] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                              Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double coef_c[2] = {0.0, 0.0};
  Eigen::Vector2d known_c = Eigen::Vector2d::Zero();
};

bool isBothAfterStep(int ref) { return ref <= mpcBothAfterStep(0); }
int stepOfBothAfter(int ref) { return mpcBothAfterStep(0) - ref; }

// `scale` and `hull` shape a both-feet support (kMpcBothSoles, mpcBothAfterStep) as in
// bothSoles()
ZmpSupport zmpSupportOf(const FootstepMpc& mpc, const FootstepMpcInput& in, int ref, double scale,
                        bool hull = false) {
  ZmpSupport z;
  if (ref == kMpcBothSoles) {
    const Carrier c = bothSoles(mpc, in, scale, hull);
    z.yaw = c.yaw;
    z.ctr = c.ctr;
    z.half = c.half;
    for (auto& k : z.known) k = c.p_known_W;
    z.known_c = c.p_known_W;
    return z;
  }
  const SoleRectangle& r = mpc.def.support;
  if (isBothAfterStep(ref)) {
    const int j = stepOfBothAfter(ref);
    const FootTerm a = footTerm(in, j);
    const FootTerm b = footTerm(in, in.steps[static_cast<std::size_t>(j)].reach_from);
    const FootTerm* feet[2] = {&a, &b};
    z.yaw = a.yaw + 0.5 * wrapAngle(b.yaw - a.yaw);
    z.ctr = r.center();
    z.half << 0.5 * scale * (r.x_max - r.x_min), 0.5 * scale * (r.y_max - r.y_min);
    // between the centres (not hull): y_lo at (1 + s)/2 of the way from the left foot to the
    // right, y_hi the mirror image; the box has no y half-size of its own then
    if (!hull) z.half.y() = 0.0;
    const double near = hull ? 1.0 : 0.5 * (1.0 + scale), far = hull ? 0.0 : 0.5 * (1.0 - scale);
    for (int i = 0; i < 2; ++i) {
      const FootTerm& f = *feet[i];
      z.var[i] = f.variable;
      // x rows and the target: the midpoint; y_lo: the right foot; y_hi: the left foot
      const bool right = f.side == Side::Right;
      const double w_row[4] = {0.5, 0.5, right ? near : far, right ? far : near};
      for (int e = 0; e < 4; ++e) {
        if (f.variable >= 0) {
          z.coef[e][i] = w_row[e];
        } else {
          z.known[e] += w_row[e] * f.p_known_W;
        }
      }
      if (f.variable >= 0) {
        z.coef_c[i] = 0.5;
      } else {
        z.known_c += 0.5 * f.p_known_W;
      }
    }
    return z;
  }
  const FootTerm f = footTerm(in, ref);
  z.yaw = f.yaw;
  z.ctr = mpc.support_center_S;
  z.half = mpc.support_half_S;
  z.var[0] = f.variable;
  for (int e = 0; e < 4; ++e) {
    if (f.variable >= 0) {
      z.coef[e][0] = 1.0;
    } else {
      z.known[e] = f.p_known_W;
    }
  }
  if (f.variable >= 0) {
    z.coef_c[0] = 1.0;
  } else {
    z.known_c = f.p_known_W;
  }
  return z;
}

// nullptr if the input is consistent with `mpc`, else the field at fault
const char* inputProblem(const FootstepMpc& mpc, const FootstepMpcInput& in) {
  const int N = mpc.def.samples;
  const int M = mpc.def.max_steps;
  if (!std::isfinite(in.t)) return "t";
  if (!in.x0_W.allFinite()) return "x0_W";
  if (!in.v_WComRef.allFinite()) return "v_WComRef";
  if (!finitePose(in.sole[0]) || !finitePose(in.sole[1])) return "sole";
  if (in.num_steps < 0 || in.num_steps > M) return "num_steps";
  if (static_cast<int>(in.steps.size()) < in.num_steps) return "steps (fewer than num_steps)";
  if (in.support.size() != N) return "support (size)";
  if (in.fixed_slack_samples < 0 || in.fixed_slack_samples > N) return "fixed_slack_samples";
  for (int k = 0; k < N; ++k) {
    const int s = in.support(k);
    const bool both_after = s <= mpcBothAfterStep(0) && mpcBothAfterStep(0) - s < in.num_steps;
    if (!(s == kMpcLeftSole || s == kMpcRightSole || s == kMpcBothSoles || both_after ||
          (s >= 0 && s < in.num_steps))) {
      return "support (entry)";
    }
  }
  for (int j = 0; j < in.num_steps; ++j) {
    const FootstepMpcStep& st = in.steps[static_cast<std::size_t>(j)];
    if (!std::isfinite(st.yaw)) return "steps.yaw";
    if (mpc.def.step_weight > 0.0 && !st.p_WRef.allFinite()) return "steps.p_WRef";
    if (!(st.reach_from == kMpcLeftSole || st.reach_from == kMpcRightSole ||
          (st.reach_from >= 0 && st.reach_from < j))) {
      return "steps.reach_from";
    }
    bool carries = false;
    for (int k = 0; k < N && !carries; ++k) {
      const int c = in.support(k);
      carries = c == j;
      if (c <= mpcBothAfterStep(0)) {
        const int after = mpcBothAfterStep(0) - c;
        carries = after == j || (after < in.num_steps && in.steps[static_cast<std::size_t>(after)].reach_from == j);
      }
    }
    // a step that carries no sample has no cost and would make the Hessian singular
    if (!carries) return "support (a previewed step carries no sample)";
  }
  if (in.frozen_first_step_p_W) {
    if (in.num_steps < 1) return "frozen_first_step_p_W (no previewed step)";
    if (!in.frozen_first_step_p_W->allFinite()) return "frozen_first_step_p_W";
  }
  if (in.wall) {
    if (!in.wall->p_W.allFinite() || !in.wall->n_W.allFinite() ||
        std::abs(in.wall->n_W.norm() - 1.0) > 1e-9) {
      return "wall (normal not unit length)";
    }
  }
  return nullptr;
}

// the rows of an axis QP at most: per sample 2 ZMP rows, per step 2 reach rows and the wall
// row, 2 capture rows and the capture wall row
int axisRowCapacity(const FootstepMpc& mpc) {
  return 2 * mpc.def.samples + 3 * mpc.def.max_steps + 3;
}
int axisVariables(const FootstepMpc& mpc) { return 2 * mpc.def.samples + mpc.def.max_steps; }

bool sizedFor(const FootstepMpc& mpc, const FootstepMpcWorkspace& ws) {
  const QpDims d = dimsOf(ws.qp);
  return d.n == mpc.n_variables && d.n_eq == 0 && d.n_in == mpc.n_inequalities &&
         ws.e_zmp.size() == mpc.def.samples && ws.warm_ids.size() == mpc.n_variables &&
         ws.last_step_ids.size() == mpc.def.max_steps &&
         ws.axis_factor.U.rows() == mpc.def.samples + mpc.def.max_steps &&
         ws.factor.J0.rows() == mpc.n_variables && ws.zmp_warm.size() == 4 * mpc.def.samples &&
         ws.axis_qp_factor.J0.rows() == axisVariables(mpc) &&
         ws.row_axis.size() == mpc.n_inequalities &&
         ws.frame_input.support.size() == mpc.def.samples &&
         static_cast<int>(ws.frame_input.steps.size()) == mpc.def.max_steps;
}

bool sizedFor(const FootstepMpc& mpc, const FootstepMpcResult& r) {
  return r.jerk_W.cols() == mpc.def.samples && r.p_WStep.cols() == mpc.def.max_steps &&
         r.p_WZmp.cols() == mpc.def.samples;
}

// the Hessian blocks of one axis that depend on the schedule: step columns and diagonal;
// a fixed step keeps a unit diagonal and no coupling, so it rests at zero
void writeHessian(const FootstepMpc& mpc, const FootstepMpcInput& in, int axis, QpProblem& qp) {
  const int N = mpc.def.samples;
  const int M = mpc.def.max_steps;
  const double beta = mpc.def.zmp_weight;
  const int u0 = mpcJerkIndex(mpc, axis, 0);
  qp.H.block(u0, u0, N, N) = mpc.H_uu;
  for (int j = 0; j < M; ++j) {
    const int f = mpcStepIndex(mpc, axis, j);
    qp.H.block(u0, f, N, 1).setZero();
    for (int jj = 0; jj < M; ++jj) qp.H(f, mpcStepIndex(mpc, axis, jj)) = 0.0;
  }
  // beta |Pzu U + e - sum_i coef_i F_i|^2 per sample: -beta coef_i Pzu(k, :)' in the jerk
  // columns of F_i, beta coef_i coef_i' between the steps
  for (int k = 0; k < N; ++k) {
    const ZmpSupport z = zmpSupportOf(mpc, in, in.support(k), mpc.def.double_support_scale);
    for (int i = 0; i < 2; ++i) {
      if (z.var[i] < 0) continue;
      const int fi = mpcStepIndex(mpc, axis, z.var[i]);
      for (int c = 0; c <= k; ++c) qp.H(u0 + c, fi) -= beta * z.coef_c[i] * mpc.Pzu(k, c);
      for (int i2 = 0; i2 < 2; ++i2) {
        if (z.var[i2] < 0) continue;
        qp.H(fi, mpcStepIndex(mpc, axis, z.var[i2])) += beta * z.coef_c[i] * z.coef_c[i2];
      }
    }
  }
  for (int j = 0; j < M; ++j) {
    const int f = mpcStepIndex(mpc, axis, j);
    // a fixed step keeps a unit diagonal and no coupling, so it rests at zero
    if (!stepIsFree(in, j)) {
      qp.H(f, f) = 1.0;
    } else {
      qp.H(f, f) += mpc.def.step_weight;
    }
    qp.H.block(f, u0, 1, N) = qp.H.block(u0, f, N, 1).transpose();
  }
}

// variable l of the axis-a QP ([U_a, F_a, sigma_a]) in the whole decision vector
int coupledIndex(const FootstepMpc& mpc, int a, int l) {
  const int N = mpc.def.samples, M = mpc.def.max_steps;
  if (l < N + M) return a * (N + M) + l;
  return mpcSlackIndex(mpc, a, l - N - M);
}

// which axis each row of the whole QP touches; false if a row touches both (or an axis QP
// would overflow), in which case the whole QP is solved
bool classifyRows(const FootstepMpc& mpc, FootstepMpcWorkspace& ws) {
  const QpProblem& qp = ws.qp;
  const int n_in = static_cast<int>(qp.C_in.rows());
  Eigen::VectorXi& mask = ws.row_axis;  // bit a set: the row has a coefficient on axis a
  mask.setZero();
  for (int a = 0; a < 2; ++a) {
    for (int l = 0; l < axisVariables(mpc); ++l) {
      const double* col = &qp.C_in(0, coupledIndex(mpc, a, l));
      for (int r = 0; r < n_in; ++r) mask(r) |= (col[r] != 0.0) << a;
    }
  }
  ws.axis_row_count[0] = ws.axis_row_count[1] = 0;
  const int cap = axisRowCapacity(mpc);
  for (int r = 0; r < n_in; ++r) {
    const int m = mask(r);
    if (m == 3) return false;
    if (m == 0) {
      mask(r) = -1;
      continue;
    }
    const int a = m == 1 ? 0 : 1;
    if (ws.axis_row_count[a] == cap) return false;
    mask(r) = a;
    ws.row_local(r) = ws.axis_row_count[a];
    ws.axis_rows(ws.axis_row_count[a]++, a) = r;
  }
  return true;
}

QpStatus worse(QpStatus a, QpStatus b) {
  const auto rank = [](QpStatus s) {
    switch (s) {
      case QpStatus::Optimal: return 0;
      case QpStatus::MaxIterations: return 1;
      case QpStatus::Infeasible: return 2;
      case QpStatus::NotPositiveDefinite: return 3;
      case QpStatus::InvalidInput: return 4;
    }
    return 4;
  };
  return rank(a) >= rank(b) ? a : b;
}

// the whole QP (built in ws.qp, its warm start in ws.warm_ids) solved as its two axis QPs,
// the outcome written into ws.qp_result as if the whole had been solved
void solveSeparated(const FootstepMpc& mpc, int n_warm, FootstepMpcWorkspace& ws) {
  const QpProblem& qp = ws.qp;
  const QpDims dims = dimsOf(qp);
  const int na = mpc.def.samples + mpc.def.max_steps;
  const int nv = axisVariables(mpc);
  QpResult& out = ws.qp_result;
  out.status = QpStatus::Optimal;
  out.invalid_field = nullptr;
  out.x.setZero();
  out.y_in.setZero();
  out.y_bnd.setZero();
  out.n_active = 0;
  out.iterations = 0;
  out.warm_rows_kept = 0;
  out.objective = 0.0;
  ws.axis_qp_factor.positive_definite = ws.axis_factor.positive_definite;
  ws.axis_qp_factor.J0.topLeftCorner(na, na) = ws.axis_factor.J0.topLeftCorner(na, na);
  for (int a = 0; a < 2; ++a) {
    QpProblem& P = ws.axis_qp[a];
    const int rows = ws.axis_row_count[a];
    const int o = mpcJerkIndex(mpc, a, 0);
    P.H.topLeftCorner(na, na) = qp.H.block(o, o, na, na);
    P.C_in.setZero();
    P.d_in.setZero();
    for (int l = 0; l < nv; ++l) {
      const int c = coupledIndex(mpc, a, l);
      P.g(l) = qp.g(c);
      const double* src = &qp.C_in(0, c);
      double* dst = &P.C_in(0, l);
      for (int i = 0; i < rows; ++i) dst[i] = src[ws.axis_rows(i, a)];
    }
    for (int i = 0; i < rows; ++i) P.d_in(i) = qp.d_in(ws.axis_rows(i, a));
    // the warm rows of this axis, in the order given
    int n_axis_warm = 0;
    for (int w = 0; w < n_warm && n_axis_warm < nv; ++w) {
      const int row = decodeConstraintId(dims, ws.warm_ids(w)).index;
      if (ws.row_axis(row) == a) ws.axis_warm(n_axis_warm++) = ws.row_local(row);
    }
    QpResult& r = ws.axis_qp_result[a];
    solveQpFactored(P, ws.axis_qp_factor, mpc.def.qp, ws.axis_qp_workspace, r,
                    std::span<const int>(ws.axis_warm.data(), static_cast<std::size_t>(n_axis_warm)));
    // back into the whole: x, multipliers and the active rows (the axis QPs have no
    // equalities and no finite bounds, so every active id is a row)
    if (r.status == QpStatus::InvalidInput && out.invalid_field == nullptr) {
      out.invalid_field = r.invalid_field;
    }
    out.status = worse(out.status, r.status);
    for (int l = 0; l < nv; ++l) out.x(coupledIndex(mpc, a, l)) = r.x(l);
    for (int i = 0; i < rows; ++i) out.y_in(ws.axis_rows(i, a)) = r.y_in(i);
    for (int q = 0; q < r.n_active; ++q) {
      out.active(out.n_active++) = inequalityId(dims, ws.axis_rows(r.active(q), a));
    }
    out.iterations += r.iterations;
    out.warm_rows_kept += r.warm_rows_kept;
    out.objective += r.objective;
  }
  for (int j = out.n_active; j < out.active.size(); ++j) out.active(j) = -1;
}

// the yaw every foot in the rows shares (the soles the schedule and the reach use, and every
// previewed step), if they share one exactly
bool commonYaw(const FootstepMpcInput& in, double& yaw) {
  bool have = false;
  const auto same = [&](double y) {
    if (!have) {
      yaw = y;
      have = true;
    }
    return y == yaw;
  };
  const auto soleYaw = [&](int ref) {
    return in.sole[ref == kMpcLeftSole ? index(Side::Left) : index(Side::Right)].yaw;
  };
  for (int k = 0; k < in.support.size(); ++k) {
    const int ref = in.support(k);
    if (ref == kMpcBothSoles) {
      if (!same(in.sole[0].yaw) || !same(in.sole[1].yaw)) return false;
    } else if (ref <= mpcBothAfterStep(0)) {
      // the step's yaw is checked below; the foot it was placed from too
      const int from = in.steps[static_cast<std::size_t>(mpcBothAfterStep(0) - ref)].reach_from;
      if (from < 0 && !same(soleYaw(from))) return false;
    } else if (ref < 0 && !same(soleYaw(ref))) {
      return false;
    }
  }
  for (int j = 0; j < in.num_steps; ++j) {
    const FootstepMpcStep& st = in.steps[static_cast<std::size_t>(j)];
    if (!same(st.yaw)) return false;
    if (st.reach_from < 0 && !same(soleYaw(st.reach_from))) return false;
  }
  return have;
}

// `in` with every point and direction turned by `angle` and `angle` added to every yaw, into
// `out` without allocating (out was made by makeFootstepMpcInput): the input seen from a frame
// turned by -angle. A wall normal within 1e-12 of an axis is put on it, so that a wall along the
// heading keeps its rows on one axis (moving the face by 1e-12 of its distance at most).
void turnInput(const FootstepMpcInput& in, double angle, FootstepMpcInput& out) {
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
  out.t = in.t;
  for (int r = 0; r < 3; ++r) {
    const Eigen::Vector2d v = in.x0_W.row(r).transpose();
    out.x0_W.row(r) = (R * v).transpose();
  }
  out.v_WComRef = R * in.v_WComRef;
  for (int s = 0; s < 2; ++s) out.sole[s] = SolePose2{R * in.sole[s].p_W, in.sole[s].yaw + angle};
  out.support = in.support;
  out.num_steps = in.num_steps;
  for (int j = 0; j < in.num_steps; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    out.steps[jj] = in.steps[jj];
    out.steps[jj].yaw = in.steps[jj].yaw + angle;
    out.steps[jj].p_WRef = R * in.steps[jj].p_WRef;
  }
  out.wall.reset();
  if (in.wall) {
    Eigen::Vector2d n = R * in.wall->n_W;
    for (int a = 0; a < 2; ++a) {
      if (std::abs(n(a)) < 1e-12) {
        n(a) = 0.0;
        n(1 - a) = n(1 - a) > 0.0 ? 1.0 : -1.0;
      }
    }
    out.wall = WallLine{R * in.wall->p_W, n};
  }
  out.fixed_slack_samples = in.fixed_slack_samples;
  out.frozen_first_step_p_W.reset();
  if (in.frozen_first_step_p_W) out.frozen_first_step_p_W = R * *in.frozen_first_step_p_W;
  out.warm_start = in.warm_start;
}

}  // namespace

FootstepMpcDef defaultFootstepMpcDef() { return FootstepMpcDef{}; }

void validateFootstepMpcDef(const FootstepMpcDef& def) {
  if (def.samples < 1 || def.samples > kMaxSamples) {
    defError("samples", "must be in [1, " + std::to_string(kMaxSamples) + "], got " +
                            std::to_string(def.samples));
  }
  requirePositive(def.period, "period");
  requirePositive(def.com_height, "com_height");
  requirePositive(def.gravity, "gravity");
  if (def.max_steps < 0 || def.max_steps > kMaxSteps) {
    defError("max_steps", "must be in [0, " + std::to_string(kMaxSteps) + "], got " +
                              std::to_string(def.max_steps));
  }
  requireNonNegative(def.velocity_weight, "velocity_weight");
  requireNonNegative(def.step_weight, "step_weight");
  requirePositive(def.zmp_weight, "zmp_weight");
  requirePositive(def.jerk_weight, "jerk_weight");
  requirePositive(def.slack_weight, "slack_weight");
  const SoleRectangle& r = def.support;
  const struct {
    double value;
    const char* field;
  } corners[] = {{r.x_min, "support.x_min"},
                 {r.x_max, "support.x_max"},
                 {r.y_min, "support.y_min"},
                 {r.y_max, "support.y_max"}};
  for (const auto& [value, field] : corners) {
    if (!std::isfinite(value)) defError(field, "must be finite, got " + formatNumber(value));
  }
  if (!(r.x_max > r.x_min)) {
    defError("support.x_max", "must be greater than x_min " + formatNumber(r.x_min) +
                                  " m, got " + formatNumber(r.x_max));
  }
  if (!(r.y_max > r.y_min)) {
    defError("support.y_max", "must be greater than y_min " + formatNumber(r.y_min) +
                                  " m, got " + formatNumber(r.y_max));
  }
  if (!(std::isfinite(def.support_scale) && def.support_scale > 0.0 && def.support_scale <= 1.0)) {
    defError("support_scale", "must be in (0, 1], got " + formatNumber(def.support_scale));
  }
  if (!(std::isfinite(def.double_support_scale) && def.double_support_scale > 0.0 &&
        def.double_support_scale <= 1.0)) {
    defError("double_support_scale", "must be in (0, 1], got " + formatNumber(def.double_support_scale));
  }
  const std::vector<DefProblem> reach = stepReachDefProblems(def.reach);
  if (!reach.empty()) defError(reach.front().field, reach.front().message);
  requireNonNegative(def.wall_clearance, "wall_clearance");
  try {
    validateQpSettings(def.qp);
  } catch (const std::invalid_argument& e) {
    defError("qp", e.what());
  }
}

FootstepMpc makeFootstepMpc(const FootstepMpcDef& def) {
  validateFootstepMpcDef(def);
  FootstepMpc mpc;
  mpc.def = def;
  mpc.model = makeCartTable(def.com_height, def.period, def.gravity);
  const int N = def.samples;
  const int M = def.max_steps;
  const double T = def.period;
  const double h = def.com_height / def.gravity;  // z_c / g [s^2]
  mpc.Ps.setZero(N, 3);
  mpc.Pvs.setZero(N, 3);
  mpc.Pas.setZero(N, 3);
  mpc.Pu.setZero(N, N);
  mpc.Pvu.setZero(N, N);
  mpc.Pau.setZero(N, N);
  for (int r = 0; r < N; ++r) {
    const double i = r + 1.0;
    mpc.Ps.row(r) << 1.0, i * T, i * i * T * T / 2.0;
    mpc.Pvs.row(r) << 0.0, 1.0, i * T;
    mpc.Pas.row(r) << 0.0, 0.0, 1.0;
    for (int c = 0; c <= r; ++c) {
      const double n = r - c;  // i - j
      mpc.Pu(r, c) = (1.0 + 3.0 * n + 3.0 * n * n) * T * T * T / 6.0;
      mpc.Pvu(r, c) = (1.0 + 2.0 * n) * T * T / 2.0;
      mpc.Pau(r, c) = T;
    }
  }
  mpc.Pzs = mpc.Ps - h * mpc.Pas;
  mpc.Pzu = mpc.Pu - h * mpc.Pau;
  mpc.H_uu = def.velocity_weight * mpc.Pvu.transpose() * mpc.Pvu +
             def.zmp_weight * mpc.Pzu.transpose() * mpc.Pzu +
             def.jerk_weight * Eigen::MatrixXd::Identity(N, N);
  mpc.support_center_S = def.support.center();
  mpc.support_half_S << 0.5 * def.support_scale * (def.support.x_max - def.support.x_min),
      0.5 * def.support_scale * (def.support.y_max - def.support.y_min);
  mpc.n_variables = 2 * (N + M) + 2 * N;
  mpc.n_inequalities = 4 * N + 5 * M + 5;
  mpc.omega = std::sqrt(def.gravity / def.com_height);
  mpc.Pxs = mpc.Ps.row(N - 1) + mpc.Pvs.row(N - 1) / mpc.omega;
  mpc.Pxu = mpc.Pu.row(N - 1) + mpc.Pvu.row(N - 1) / mpc.omega;
  return mpc;
}

int mpcJerkIndex(const FootstepMpc& mpc, int axis, int k) {
  return axis * (mpc.def.samples + mpc.def.max_steps) + k;
}
int mpcStepIndex(const FootstepMpc& mpc, int axis, int j) {
  return axis * (mpc.def.samples + mpc.def.max_steps) + mpc.def.samples + j;
}
int mpcSlackIndex(const FootstepMpc& mpc, int axis, int k) {
  return 2 * (mpc.def.samples + mpc.def.max_steps) + 2 * k + axis;
}
int mpcZmpRow(const FootstepMpc&, int k, int edge) { return 4 * k + edge; }
int mpcReachRow(const FootstepMpc& mpc, int j, int row) {
  return 4 * mpc.def.samples + 5 * j + row;
}
int mpcWallRow(const FootstepMpc& mpc, int j) { return 4 * mpc.def.samples + 5 * j + 4; }
int mpcCaptureRow(const FootstepMpc& mpc, int row) {
  return 4 * mpc.def.samples + 5 * mpc.def.max_steps + row;
}

FootstepMpcInput makeFootstepMpcInput(const FootstepMpc& mpc) {
  FootstepMpcInput in;
  in.support = Eigen::VectorXi::Constant(mpc.def.samples, kMpcLeftSole);
  in.steps.resize(static_cast<std::size_t>(mpc.def.max_steps));
  return in;
}

void setWalkingSchedule(const FootstepMpc& mpc, Side stance, std::span<const double> t_transfer,
                        FootstepMpcInput& input) {
  const int N = mpc.def.samples;
  const double T = mpc.def.period;
  const double eps = 1e-9 * T;
  const int available = std::min(static_cast<int>(t_transfer.size()), mpc.def.max_steps);
  int m = 0;
  while (m < available && t_transfer[static_cast<std::size_t>(m)] <= N * T + eps) ++m;
  input.num_steps = m;
  for (int k = 0; k < N; ++k) {
    const double t = (k + 1) * T;
    int carrier = mpcSole(stance);
    for (int j = 0; j < m; ++j) {
      if (t >= t_transfer[static_cast<std::size_t>(j)] - eps) carrier = j;
    }
    input.support(k) = carrier;
  }
  Side side = otherSide(stance);
  for (int j = 0; j < m; ++j) {
    FootstepMpcStep& st = input.steps[static_cast<std::size_t>(j)];
    st.side = side;
    // the other foot was last placed by the previous step, or stands where it is now
    st.reach_from = j == 0 ? mpcSole(stance) : j - 1;
    side = otherSide(side);
  }
}

const char* toString(FootstepMpcStatus status) {
  switch (status) {
    case FootstepMpcStatus::Optimal: return "optimal";
    case FootstepMpcStatus::Infeasible: return "infeasible";
    case FootstepMpcStatus::MaxIterations: return "max_iterations";
    case FootstepMpcStatus::NumericalFailure: return "numerical_failure";
    case FootstepMpcStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

FootstepMpcResult makeFootstepMpcResult(const FootstepMpc& mpc) {
  const int N = mpc.def.samples;
  const int M = mpc.def.max_steps;
  FootstepMpcResult r;
  r.jerk_W = Eigen::Matrix2Xd::Zero(2, N);
  r.p_WStep = Eigen::Matrix2Xd::Zero(2, M);
  r.slack_W = Eigen::Matrix2Xd::Zero(2, N);
  r.p_WCom = Eigen::Matrix2Xd::Zero(2, N);
  r.v_WCom = Eigen::Matrix2Xd::Zero(2, N);
  r.a_WCom = Eigen::Matrix2Xd::Zero(2, N);
  r.p_WZmp = Eigen::Matrix2Xd::Zero(2, N);
  return r;
}

FootstepMpcWorkspace makeFootstepMpcWorkspace(const FootstepMpc& mpc) {
  const int N = mpc.def.samples;
  const QpDims dims{mpc.n_variables, 0, mpc.n_inequalities};
  FootstepMpcWorkspace ws;
  ws.qp = makeQpProblem(dims);
  ws.qp.H.setZero();
  // the slack block is constant and decoupled from everything: in the scaled slack
  // sigma = sqrt(w_S) S it is the identity (see solveFootstepMpc)
  for (int a = 0; a < 2; ++a) {
    for (int k = 0; k < N; ++k) {
      const int s = mpcSlackIndex(mpc, a, k);
      ws.qp.H(s, s) = 1.0;
    }
  }
  ws.axis_factor = makeQpHessianFactor(N + mpc.def.max_steps);
  ws.factor = makeQpHessianFactor(mpc.n_variables);
  ws.factor.J0.setIdentity();  // the slack block stays the identity
  ws.qp_workspace = makeQpWorkspace(dims);
  // the two axis QPs: H = blkdiag(H_a, I), the identity part set here once
  const QpDims axis_dims{axisVariables(mpc), 0, axisRowCapacity(mpc)};
  for (int a = 0; a < 2; ++a) {
    ws.axis_qp[a] = makeQpProblem(axis_dims);
    ws.axis_qp_result[a] = makeQpResult(axis_dims);
  }
  ws.axis_qp_workspace = makeQpWorkspace(axis_dims);
  ws.axis_qp_factor = makeQpHessianFactor(axis_dims.n);
  ws.axis_qp_factor.J0.setIdentity();
  ws.row_axis = Eigen::VectorXi::Zero(mpc.n_inequalities);
  ws.row_local = Eigen::VectorXi::Zero(mpc.n_inequalities);
  ws.axis_rows = Eigen::MatrixXi::Zero(axisRowCapacity(mpc), 2);
  ws.axis_warm = Eigen::VectorXi::Zero(axis_dims.n);
  ws.frame_input = makeFootstepMpcInput(mpc);
  ws.qp_result = makeQpResult(dims);
  ws.e_zmp = Eigen::VectorXd::Zero(N);
  ws.e_vel = Eigen::VectorXd::Zero(N);
  ws.tmp = Eigen::VectorXd::Zero(N);
  ws.warm_ids = Eigen::VectorXi::Constant(mpc.n_variables, -1);
  ws.zmp_warm = Eigen::VectorXi::Zero(4 * N);
  ws.last_active_rows = Eigen::VectorXi::Constant(mpc.n_variables, -1);
  ws.last_step_ids = Eigen::VectorXi::Constant(mpc.def.max_steps, -1);
  return ws;
}

void solveFootstepMpc(const FootstepMpc& mpc, const FootstepMpcInput& world_in,
                      FootstepMpcWorkspace& ws, FootstepMpcResult& out) {
  out.invalid_field = nullptr;
  if (!sizedFor(mpc, out)) {
    // nothing of the right size to report the plan into
    out.status = FootstepMpcStatus::InvalidInput;
    out.invalid_field = "result";
    return;
  }
  out.iterations = 0;
  out.warm_rows_kept = 0;
  out.n_active = 0;
  out.objective = 0.0;
  out.separated = false;
  out.num_steps = world_in.num_steps;
  if (!sizedFor(mpc, ws)) {
    out.status = FootstepMpcStatus::InvalidInput;
    out.invalid_field = "workspace";
    return;
  }
  if (const char* field = inputProblem(mpc, world_in)) {
    out.status = FootstepMpcStatus::InvalidInput;
    out.qp_status = QpStatus::InvalidInput;
    out.invalid_field = field;
    ws.has_last = false;
    return;
  }
  // every foot at one heading theta != 0: solve in the frame turned by theta, where every yaw
  // is 0 and the rows need not mix the axes (the problem is rotation invariant: norms in the
  // cost, geometry in the rows); the plan is turned back at the end
  double theta = 0.0;
  const bool turned = commonYaw(world_in, theta) && theta != 0.0;
  if (turned) turnInput(world_in, -theta, ws.frame_input);
  const FootstepMpcInput& in = turned ? ws.frame_input : world_in;
  const FootstepMpcDef& def = mpc.def;
  const int N = def.samples;
  const int M = def.max_steps;
  const int n_fixed_slack = in.fixed_slack_samples;
  QpProblem& qp = ws.qp;

  // Hessian: the two axes share their block; the slack block was set at creation
  writeHessian(mpc, in, 0, qp);
  writeHessian(mpc, in, 1, qp);

  // gradient, one axis at a time: g_U = alpha Pvu' e_v + beta Pzu' e_z, g_F = -beta sum e_z
  qp.g.setZero();
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d x0 = in.x0_W.col(a);
    ws.e_vel.noalias() = mpc.Pvs * x0;
    ws.e_vel.array() -= in.v_WComRef(a);
    ws.e_zmp.noalias() = mpc.Pzs * x0;
    for (int k = 0; k < N; ++k) {
      // the support centre, known except for the free steps' positions
      const ZmpSupport z = zmpSupportOf(mpc, in, in.support(k), def.double_support_scale);
      const Eigen::Vector2d center_W = Eigen::Rotation2Dd(z.yaw) * z.ctr + z.known_c;
      ws.e_zmp(k) -= center_W(a);
    }
    auto g_u = qp.g.segment(mpcJerkIndex(mpc, a, 0), N);
    g_u.noalias() = def.velocity_weight * mpc.Pvu.transpose() * ws.e_vel;
    g_u.noalias() += def.zmp_weight * mpc.Pzu.transpose() * ws.e_zmp;
    for (int k = 0; k < N; ++k) {
      const ZmpSupport z = zmpSupportOf(mpc, in, in.support(k), def.double_support_scale);
      for (int i = 0; i < 2; ++i) {
        if (z.var[i] >= 0) qp.g(mpcStepIndex(mpc, a, z.var[i])) -= def.zmp_weight * z.coef_c[i] * ws.e_zmp(k);
      }
    }
    // the steps' pull towards their reference positions: w_F/2 |F_j - F_ref,j|^2
    if (def.step_weight > 0.0) {
      for (int j = 0; j < in.num_steps; ++j) {
        if (!stepIsFree(in, j)) continue;
        qp.g(mpcStepIndex(mpc, a, j)) -= def.step_weight * in.steps[static_cast<std::size_t>(j)].p_WRef(a);
      }
    }
  }

  // inequality rows C_in z >= d_in; unused rows stay zero with d = 0 (always true)
  qp.C_in.setZero();
  qp.d_in.setZero();
  // the QP's slack variable is sigma = sqrt(w_S) S: its Hessian block is the identity
  // whatever w_S, so a huge slack weight (nearly hard bounds) does not ruin the Hessian's
  // conditioning, and S enters the rows as sigma / sqrt(w_S)
  const double inv_sqrt_ws = 1.0 / std::sqrt(def.slack_weight);
  for (int k = 0; k < N; ++k) {
    // eq. 5.10 in the support's frame: lo <= R' (Z + S - p_e) <= hi, as four >= rows, each
    // relative to its reference point p_e
    const ZmpSupport z = zmpSupportOf(mpc, in, in.support(k), def.double_support_scale);
    const Eigen::Vector2d& ctr = z.ctr;
    const Eigen::Vector2d& half = z.half;
    const double cs = std::cos(z.yaw), sn = std::sin(z.yaw);
    const Eigen::Vector2d w[4] = {{cs, sn}, {-cs, -sn}, {-sn, cs}, {sn, -cs}};
    const double bound[4] = {ctr.x() - half.x(), -(ctr.x() + half.x()), ctr.y() - half.y(),
                             -(ctr.y() + half.y())};
    const double zs[2] = {mpc.Pzs.row(k).dot(in.x0_W.col(0)), mpc.Pzs.row(k).dot(in.x0_W.col(1))};
    for (int e = 0; e < 4; ++e) {
      const int row = mpcZmpRow(mpc, k, e);
      double d = bound[e] - w[e].x() * zs[0] - w[e].y() * zs[1];
      for (int a = 0; a < 2; ++a) {
        const int u0 = mpcJerkIndex(mpc, a, 0);
        for (int col = 0; col <= k; ++col) qp.C_in(row, u0 + col) = w[e](a) * mpc.Pzu(k, col);
        if (k >= n_fixed_slack) qp.C_in(row, mpcSlackIndex(mpc, a, k)) = w[e](a) * inv_sqrt_ws;
        for (int i = 0; i < 2; ++i) {
          if (z.var[i] >= 0) qp.C_in(row, mpcStepIndex(mpc, a, z.var[i])) += -w[e](a) * z.coef[e][i];
        }
        d += w[e](a) * z.known[e](a);
      }
      qp.d_in(row) = d;
    }
  }
  for (int j = 0; j < in.num_steps; ++j) {
    if (!stepIsFree(in, j)) continue;
    const FootstepMpcStep& st = in.steps[static_cast<std::size_t>(j)];
    // reach: A R_P' (F_j - F_P) <= b in the previous foot's frame P, as -A R_P' F_j
    // + A R_P' F_P >= -b
    const StepReachPolygon poly = stepReachPolygon(def.reach, st.side);
    const Carrier P = carrierOf(mpc, in, st.reach_from);
    const Eigen::Matrix2d R_WP = Eigen::Rotation2Dd(P.yaw).toRotationMatrix();
    const Eigen::Matrix<double, 4, 2> A_W = poly.A * R_WP.transpose();
    for (int r = 0; r < 4; ++r) {
      const int row = mpcReachRow(mpc, j, r);
      double d = -poly.b(r);
      for (int a = 0; a < 2; ++a) {
        qp.C_in(row, mpcStepIndex(mpc, a, j)) = -A_W(r, a);
        if (P.variable >= 0) {
          qp.C_in(row, mpcStepIndex(mpc, a, P.variable)) = A_W(r, a);
        } else {
          d -= A_W(r, a) * P.p_known_W(a);
        }
      }
      qp.d_in(row) = d;
    }
    // wall: n' (F_j - p_wall) >= clearance
    if (in.wall) {
      const int row = mpcWallRow(mpc, j);
      for (int a = 0; a < 2; ++a) qp.C_in(row, mpcStepIndex(mpc, a, j)) = in.wall->n_W(a);
      qp.d_in(row) = def.wall_clearance + in.wall->n_W.dot(in.wall->p_W);
    }
  }

  if (def.capture_constraint) {
    // the DCM at sample N inside the box, in the last support's frame L, that holds its sole
    // and the reach of the next swing foot (the other side): x in [-backward, forward], y from
    // the sole's inner edge to width_max on the swing side (the box of the union: a little
    // more than the hull near its corners, which the capture approximation does not resolve)
    const int last = in.support(N - 1);
    const bool both = last == kMpcBothSoles || isBothAfterStep(last);
    // standing at the end of the horizon: the DCM inside the ZMP's own box of that support,
    // where the ZMP can hold it without a step (a DCM outside it, e.g. over the outer sole
    // once the feet stand, runs away after the horizon)
    const ZmpSupport L = zmpSupportOf(mpc, in, last, def.double_support_scale);
    double x_lo, x_hi, y_lo, y_hi;
    if (both) {
      x_lo = L.ctr.x() - L.half.x();
      x_hi = L.ctr.x() + L.half.x();
      y_lo = L.ctr.y() - L.half.y();
      y_hi = L.ctr.y() + L.half.y();
    } else {
      const Side last_side = last < 0 ? (last == kMpcLeftSole ? Side::Left : Side::Right)
                                      : in.steps[static_cast<std::size_t>(last)].side;
      const bool next_left = otherSide(last_side) == Side::Left;
      const SoleRectangle& sole = def.support;
      x_lo = std::min(-def.reach.backward, sole.x_min);
      x_hi = std::max(def.reach.forward, sole.x_max);
      y_lo = next_left ? sole.y_min : -def.reach.width_max;
      y_hi = next_left ? def.reach.width_max : sole.y_max;
    }
    const double cs = std::cos(L.yaw), sn = std::sin(L.yaw);
    const Eigen::Vector2d w[4] = {{cs, sn}, {-cs, -sn}, {-sn, cs}, {sn, -cs}};
    const double bound[4] = {x_lo, -x_hi, y_lo, -y_hi};
    const double xs[2] = {mpc.Pxs.dot(in.x0_W.col(0)), mpc.Pxs.dot(in.x0_W.col(1))};
    for (int e = 0; e < 4; ++e) {
      const int row = mpcCaptureRow(mpc, e);
      double d = bound[e] - w[e].x() * xs[0] - w[e].y() * xs[1];
      for (int a = 0; a < 2; ++a) {
        const int u0 = mpcJerkIndex(mpc, a, 0);
        for (int col = 0; col < N; ++col) qp.C_in(row, u0 + col) = w[e](a) * mpc.Pxu(col);
        for (int i = 0; i < 2; ++i) {
          if (L.var[i] >= 0) qp.C_in(row, mpcStepIndex(mpc, a, L.var[i])) += -w[e](a) * L.coef[e][i];
        }
        d += w[e](a) * L.known[e](a);
      }
      qp.d_in(row) = d;
    }
    // the next foot goes where the DCM is: it keeps the wall clearance too
    if (in.wall) {
      const int row = mpcCaptureRow(mpc, 4);
      double d = def.wall_clearance + in.wall->n_W.dot(in.wall->p_W);
      for (int a = 0; a < 2; ++a) {
        const int u0 = mpcJerkIndex(mpc, a, 0);
        for (int col = 0; col < N; ++col) qp.C_in(row, u0 + col) = in.wall->n_W(a) * mpc.Pxu(col);
        d -= in.wall->n_W(a) * xs[a];
      }
      qp.d_in(row) = d;
    }
  }

  // warm start: the last active rows, ZMP rows moved back by the samples elapsed, step rows
  // following their step's id. They are handed over step and capture rows first, then ZMP
  // rows by sample: the QP's Givens rotations for a new row sweep J's columns from the row's
  // last nonzero down, and with the slack stored sample by sample at the end of the vector a
  // ZMP row of sample k reaches no further than sample k's slack, so the columns of later
  // samples' slack stay untouched until their rows come (about a third less work)
  int n_warm = 0;
  ws.zmp_warm.setZero();
  if (in.warm_start && ws.has_last) {
    const double elapsed = (in.t - ws.last_t) / def.period;
    const long shift = std::lround(elapsed);
    if (shift >= 0 && shift < N) {
      for (int q = 0; q < ws.last_n_active; ++q) {
        const int row = ws.last_active_rows(q);
        int mapped = -1;
        if (row < 4 * N) {
          const int k = row / 4 - static_cast<int>(shift);
          if (k >= 0) mapped = mpcZmpRow(mpc, k, row % 4);
        } else if (row >= mpcCaptureRow(mpc, 0)) {
          mapped = row;
        } else {
          const int j_last = (row - 4 * N) / 5;
          const int r = (row - 4 * N) % 5;
          const int id = ws.last_step_ids(j_last);
          int j_new = -1;
          if (id < 0) {
            j_new = j_last;
          } else {
            for (int j = 0; j < in.num_steps; ++j) {
              if (in.steps[static_cast<std::size_t>(j)].id == id) j_new = j;
            }
          }
          if (j_new >= 0 && j_new < in.num_steps) mapped = 4 * N + 5 * j_new + r;
        }
        if (mapped < 0) continue;
        if (mapped < 4 * N) {
          ws.zmp_warm(mapped) = 1;
        } else if (n_warm < ws.warm_ids.size()) {
          ws.warm_ids(n_warm++) = inequalityId(dimsOf(qp), mapped);
        }
      }
      for (int row = 0; row < 4 * N && n_warm < ws.warm_ids.size(); ++row) {
        if (ws.zmp_warm(row)) ws.warm_ids(n_warm++) = inequalityId(dimsOf(qp), row);
      }
    }
  }

  // the factor of H from the factor of one axis' block: (N + M)^3 instead of n^3 work, and
  // the same numbers as factorizing H whole (the zero blocks add exact zeros)
  const int na = N + M;
  factorQpHessian(qp.H.topLeftCorner(na, na), def.qp, ws.axis_factor);

  QpResult& qr = ws.qp_result;
  out.separated = classifyRows(mpc, ws);
  if (out.separated) {
    solveSeparated(mpc, n_warm, ws);
  } else {
    ws.factor.positive_definite = ws.axis_factor.positive_definite;
    for (int a = 0; a < 2; ++a) {
      const int o = mpcJerkIndex(mpc, a, 0);
      ws.factor.J0.block(o, o, na, na) = ws.axis_factor.J0.topLeftCorner(na, na);
    }
    solveQpFactored(qp, ws.factor, def.qp, ws.qp_workspace, qr,
                    std::span<const int>(ws.warm_ids.data(), static_cast<std::size_t>(n_warm)));
  }

  out.qp_status = qr.status;
  switch (qr.status) {
    case QpStatus::Optimal: out.status = FootstepMpcStatus::Optimal; break;
    case QpStatus::Infeasible: out.status = FootstepMpcStatus::Infeasible; break;
    case QpStatus::MaxIterations: out.status = FootstepMpcStatus::MaxIterations; break;
    case QpStatus::NotPositiveDefinite:
    case QpStatus::InvalidInput: out.status = FootstepMpcStatus::NumericalFailure; break;
  }
  out.iterations = qr.iterations;
  out.warm_rows_kept = qr.warm_rows_kept;
  out.n_active = qr.n_active;
  out.objective = qr.objective;

  // remember the active rows for the next warm start (only after an optimum)
  ws.has_last = qr.status == QpStatus::Optimal;
  ws.last_t = in.t;
  ws.last_n_active = 0;
  if (ws.has_last) {
    for (int q = 0; q < qr.n_active; ++q) {
      const QpConstraintRef ref = decodeConstraintId(dimsOf(qp), qr.active(q));
      if (ref.kind == QpConstraintKind::Inequality) ws.last_active_rows(ws.last_n_active++) = ref.index;
    }
    for (int j = 0; j < M; ++j) {
      ws.last_step_ids(j) = j < in.num_steps ? in.steps[static_cast<std::size_t>(j)].id : -1;
    }
  }

  // the plan; fixed variables report their value
  const Eigen::VectorXd& z = qr.x;
  out.max_slack = 0.0;
  for (int a = 0; a < 2; ++a) {
    for (int k = 0; k < N; ++k) {
      out.jerk_W(a, k) = z(mpcJerkIndex(mpc, a, k));
      out.slack_W(a, k) =
          k >= n_fixed_slack ? z(mpcSlackIndex(mpc, a, k)) / std::sqrt(def.slack_weight) : 0.0;
    }
    for (int j = 0; j < M; ++j) {
      if (stepIsFree(in, j)) {
        out.p_WStep(a, j) = z(mpcStepIndex(mpc, a, j));
      } else if (j < in.num_steps) {
        out.p_WStep(a, j) = (*in.frozen_first_step_p_W)(a);
      } else {
        out.p_WStep(a, j) = 0.0;
      }
    }
    const Eigen::Vector3d x0 = in.x0_W.col(a);
    const auto U = z.segment(mpcJerkIndex(mpc, a, 0), N);
    ws.tmp.noalias() = mpc.Ps * x0;
    ws.tmp.noalias() += mpc.Pu * U;
    out.p_WCom.row(a) = ws.tmp.transpose();
    ws.tmp.noalias() = mpc.Pvs * x0;
    ws.tmp.noalias() += mpc.Pvu * U;
    out.v_WCom.row(a) = ws.tmp.transpose();
    ws.tmp.noalias() = mpc.Pas * x0;
    ws.tmp.noalias() += mpc.Pau * U;
    out.a_WCom.row(a) = ws.tmp.transpose();
    ws.tmp.noalias() = mpc.Pzs * x0;
    ws.tmp.noalias() += mpc.Pzu * U;
    out.p_WZmp.row(a) = ws.tmp.transpose();
  }
  if (turned) {
    // back to the world; a frozen step reports exactly the position it was given
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(theta).toRotationMatrix();
    for (Eigen::Matrix2Xd* m : {&out.jerk_W, &out.p_WStep, &out.slack_W, &out.p_WCom,
                                &out.v_WCom, &out.a_WCom, &out.p_WZmp}) {
      for (int c = 0; c < m->cols(); ++c) {
        const Eigen::Vector2d v = m->col(c);
        m->col(c) = R * v;
      }
    }
    if (world_in.frozen_first_step_p_W) out.p_WStep.col(0) = *world_in.frozen_first_step_p_W;
  }
  for (int k = 0; k < N; ++k) out.max_slack = std::max(out.max_slack, out.slack_W.col(k).norm());
  out.x0_W = world_in.x0_W;
  out.jerk0_W = out.jerk_W.col(0);
}

ComZmp2 footstepMpcStateAt(const FootstepMpc& mpc, const Eigen::Matrix<double, 3, 2>& x0_W,
                           const Eigen::Vector2d& jerk_W, double tau) {
  const double t = std::clamp(tau, 0.0, mpc.def.period);
  ComZmp2 out;
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d x = cartTableStateAt(x0_W.col(a), jerk_W(a), t);
    out.p_WCom(a) = x(0);
    out.v_WCom(a) = x(1);
    out.a_WCom(a) = x(2);
    out.p_WZmp(a) = cartTableZmp(mpc.model, x);
  }
  return out;
}

ComZmp2 footstepMpcPlanAt(const FootstepMpc& mpc, const FootstepMpcResult& result, double tau) {
  const double T = mpc.def.period;
  const int N = mpc.def.samples;
  const double t = std::clamp(tau, 0.0, N * T);
  const int k = std::min(static_cast<int>(t / T), N - 1);
  if (k == 0) return footstepMpcStateAt(mpc, result.x0_W, result.jerk_W.col(0), t);
  Eigen::Matrix<double, 3, 2> x;
  x.row(0) = result.p_WCom.col(k - 1).transpose();
  x.row(1) = result.v_WCom.col(k - 1).transpose();
  x.row(2) = result.a_WCom.col(k - 1).transpose();
  return footstepMpcStateAt(mpc, x, result.jerk_W.col(k), t - k * T);
}

ComZmp2 footstepMpcReferenceAt(const FootstepMpc& mpc, const FootstepMpcResult& result,
                               double tau) {
  return footstepMpcStateAt(mpc, result.x0_W, result.jerk0_W, tau);
}

}  // namespace pushsim::control
