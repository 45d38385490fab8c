#include "control/walking/zmp_preview.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pushsim::control {
namespace {

constexpr double kZc = 0.78;  // the humanoid's standing CoM height [m]

ZmpPreviewDef humanoidDef(double period = 0.005, int samples = 320) {
  ZmpPreviewDef def = defaultZmpPreviewDef();
  def.com_height = kZc;
  def.period = period;
  def.preview_samples = samples;
  return def;
}

// the reference ZMP per sample, both axes, long enough for every window of `samples` steps
using Reference = std::function<Eigen::Vector2d(int)>;
Eigen::Matrix2Xd sampled(const Reference& ref, int samples, int window) {
  Eigen::Matrix2Xd r(2, samples + window);
  for (int k = 0; k < r.cols(); ++k) r.col(k) = ref(k);
  return r;
}

// a closed-loop run: index k is sample k (after the k-th step, which starts period k)
struct Trace {
  std::vector<Eigen::Vector2d> p;  // model ZMP C x_k [m]
  std::vector<Eigen::Vector2d> c;  // model CoM [m]
  std::vector<Eigen::Vector2d> u;  // jerk held over [kT, (k+1)T] [m/s^3]
  ZmpPreviewState last;
};

// `jerk_bias` is added to the law's jerk before the cart integrates it (a disturbance)
Trace simulate(const ZmpPreviewGains& g, ZmpPreviewState s, const Eigen::Matrix2Xd& ref,
               int samples, const Eigen::Vector2d& jerk_bias = Eigen::Vector2d::Zero()) {
  const int window = static_cast<int>(g.Gd.size()) + 1;
  Trace out;
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector2d u = stepZmpPreview(g, s, ref.middleCols(k, window));
    s.jerk_W += jerk_bias;
    out.p.push_back((g.model.C * s.x_W).transpose());
    out.c.push_back(s.x_W.row(0).transpose());
    out.u.push_back(u);
  }
  out.last = s;
  return out;
}

// the cost sum_{k=1..K} Qe e_k^2 + R (u_k - u_{k-1})^2 (u_{-1} = 0) of axis a
double cost(const ZmpPreviewDef& def, const Trace& r, const Eigen::Matrix2Xd& ref, int a) {
  double J = 0.0, previous = 0.0;
  for (std::size_t k = 0; k < r.u.size(); ++k) {
    const double e = r.p[k](a) - ref(a, static_cast<Eigen::Index>(k));
    if (k > 0) J += def.zmp_error_weight * e * e;
    J += def.jerk_change_weight * (r.u[k](a) - previous) * (r.u[k](a) - previous);
    previous = r.u[k](a);
  }
  return J;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

// The same tracking problem as one least-squares problem over a finite horizon, without the
// Riccati equation (the stacked form of thesis eqs. 4.8-4.10, CONTROL_NOTES sec. 5.2): from
// rest at 0 with u_{-1} = 0, the ZMP p_k = sum_{i<k} Pzu(k, i) u_i with
// Pzu(k, i) = (1 + 3n + 3n^2) T^3 / 6 - T z_c / g, n = k - 1 - i, and the cost
// sum_{k=1..H} Qe (p_k - r_k)^2 + R (u_k - u_{k-1})^2. Returns p_0..p_H.
std::vector<double> batchOptimum(const ZmpPreviewDef& def, const std::vector<double>& r, int H,
                                 double* J) {
  const double T = def.period, h = def.com_height / def.gravity;
  Eigen::MatrixXd Pzu = Eigen::MatrixXd::Zero(H, H);
  for (int k = 1; k <= H; ++k) {
    for (int i = 0; i < k; ++i) {
      const double n = k - 1 - i;
      Pzu(k - 1, i) = (1 + 3 * n + 3 * n * n) * T * T * T / 6 - T * h;
    }
  }
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(H, H);
  for (int i = 1; i < H; ++i) D(i, i - 1) = -1.0;
  Eigen::MatrixXd M(2 * H, H);
  M << std::sqrt(def.zmp_error_weight) * Pzu, std::sqrt(def.jerk_change_weight) * D;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * H);
  for (int k = 1; k <= H; ++k) b(k - 1) = std::sqrt(def.zmp_error_weight) * r[k];
  const Eigen::VectorXd U = M.householderQr().solve(b);
  *J = (M * U - b).squaredNorm();
  const Eigen::VectorXd p = Pzu * U;
  std::vector<double> out(H + 1, 0.0);
  for (int k = 1; k <= H; ++k) out[k] = p(k - 1);
  return out;
}

// The law's closed loop on one axis, as a system driven by an extra jerk f_k: with
// z_k = [E_{k-1}; x_k], E_k = E_{k-1} + C x_k - r_k and u_k = -Gi E_k - Gx x_k + ... + f_k,
//     z_{k+1} = M z_k + [0; B] f_k,    M = [[1, C], [-B Gi, A - B (Gi C + Gx)]].
// Two runs of the same gains that differ only in their feed-forward differ in ZMP by the
// response of this system to the difference.
struct ClosedLoop {
  Eigen::Matrix4d M;
  Eigen::Vector4d Bz;
  Eigen::RowVector4d Cz;  // p_k = Cz z_k
};

ClosedLoop closedLoop(const ZmpPreviewGains& g) {
  const CartTable& m = g.model;
  ClosedLoop cl;
  cl.M.setZero();
  cl.M(0, 0) = 1.0;
  cl.M.block<1, 3>(0, 1) = m.C;
  cl.M.block<3, 1>(1, 0) = -m.B * g.Gi;
  cl.M.block<3, 3>(1, 1) = m.A - m.B * (g.Gi * m.C + g.Gx);
  cl.Bz << 0.0, m.B;
  cl.Cz << 0.0, m.C;
  return cl;
}

// ZMP response p_0..p_K to the extra jerk f_0..f_{K-1}, from z_0 = 0
std::vector<double> response(const ClosedLoop& cl, const std::vector<double>& f) {
  std::vector<double> p(f.size() + 1, 0.0);
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  for (std::size_t k = 0; k < f.size(); ++k) {
    z = cl.M * z + cl.Bz * f[k];
    p[k + 1] = cl.Cz * z;
  }
  return p;
}

// ||h||_1 of the impulse response from f to p: sup |response| <= ||h||_1 sup |f|
double l1Norm(const ClosedLoop& cl) {
  double s = 0.0;
  Eigen::Vector4d z = cl.Bz;
  for (int n = 0; n < 20000; ++n) {
    s += std::abs(cl.Cz * z);
    z = cl.M * z;
  }
  return s;
}

TEST(ZmpPreview, DefaultsAndValidationNameTheField) {
  const ZmpPreviewDef def = defaultZmpPreviewDef();
  EXPECT_EQ(def.com_height, 0.0);
  EXPECT_EQ(def.period, 0.005);
  EXPECT_EQ(def.preview_samples, 320);
  EXPECT_EQ(def.preview_samples, previewSamplesFor(1.6, def.period));
  EXPECT_EQ(previewSamplesFor(1.6, 0.001), 1600);
  EXPECT_EQ(def.zmp_error_weight, 1.0);
  EXPECT_EQ(def.jerk_change_weight, 1e-6);
  EXPECT_EQ(def.gravity, 9.81);
  EXPECT_THROW(previewSamplesFor(1.6, 0.0), std::invalid_argument);
  EXPECT_THROW(previewSamplesFor(1e9, 1e-3), std::invalid_argument);

  const auto message = [](const ZmpPreviewDef& d) {
    try {
      designZmpPreview(d);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(def).find("ZmpPreviewDef.com_height"), std::string::npos);  // required
  ZmpPreviewDef d = humanoidDef();
  EXPECT_EQ(message(d), "");
  d.period = -0.005;
  EXPECT_NE(message(d).find("ZmpPreviewDef.period"), std::string::npos);
  d = humanoidDef();
  d.preview_samples = 0;
  EXPECT_NE(message(d).find("ZmpPreviewDef.preview_samples"), std::string::npos);
  d = humanoidDef();
  d.zmp_error_weight = 0.0;
  EXPECT_NE(message(d).find("ZmpPreviewDef.zmp_error_weight"), std::string::npos);
  d = humanoidDef();
  d.jerk_change_weight = std::nan("");
  EXPECT_NE(message(d).find("ZmpPreviewDef.jerk_change_weight"), std::string::npos);
  d = humanoidDef();
  d.gravity = -9.81;
  EXPECT_NE(message(d).find("ZmpPreviewDef.gravity"), std::string::npos);
}

// the design is the DARE of CONTROL_NOTES 5.1 and its gains, recomputed here from P
TEST(ZmpPreview, DesignSolvesTheDareAndStabilizes) {
  for (const auto& [T, N] : {std::pair{0.005, 320}, std::pair{0.001, 1600}}) {
    const ZmpPreviewGains g = designZmpPreview(humanoidDef(T, N));
    ASSERT_EQ(g.status, ZmpPreviewStatus::Ok) << g.message;
    EXPECT_TRUE(g.message.empty());
    EXPECT_EQ(g.dare.status, DareStatus::Ok);
    EXPECT_LT(g.dare.residual, 1e-9) << T;
    EXPECT_LT(g.spectral_radius, 1.0) << T;
    EXPECT_EQ(g.spectral_radius, g.dare.spectral_radius);

    const CartTable& m = g.model;
    Eigen::Matrix4d At = Eigen::Matrix4d::Zero();
    At(0, 0) = 1.0;
    At.block<1, 3>(0, 1) = m.C * m.A;
    At.block<3, 3>(1, 1) = m.A;
    Eigen::Vector4d Bt;
    Bt(0) = m.C.dot(m.B);
    Bt.tail<3>() = m.B;
    EXPECT_LT((g.A_aug - At).cwiseAbs().maxCoeff(), 1e-16);
    EXPECT_LT((g.B_aug - Bt).cwiseAbs().maxCoeff(), 1e-20);
    const Eigen::Matrix4d P = g.dare.P;
    const double S = g.def.jerk_change_weight + Bt.dot(P * Bt);
    const Eigen::RowVector4d K = Bt.transpose() * P * At / S;
    EXPECT_NEAR(g.Gi, K(0), 1e-9 * std::abs(K(0)));
    EXPECT_LT((g.Gx - K.tail<3>()).norm(), 1e-9 * K.norm());
    const Eigen::Matrix4d Ac = At - Bt * K;
    Eigen::Matrix4d AcT_power = Eigen::Matrix4d::Identity();
    for (int j : {1, 2, 50, N}) {
      AcT_power = Eigen::Matrix4d::Identity();
      for (int i = 1; i < j; ++i) AcT_power = AcT_power * Ac.transpose();
      const double Gd_j = -Bt.dot(AcT_power * P.col(0)) / S;
      EXPECT_NEAR(g.Gd(j - 1), Gd_j, 1e-9 * std::abs(g.Gd(0))) << T << " j " << j;
    }
  }
}

// the gains fade over the window (the default 1.6 s cuts below 1 % of the largest), so a
// longer window only appends gains; and the law without a window is translation invariant,
// Gx(1) = -sum_{j>=1} Gd(j) (proof in zmp_preview.hpp), which Gd_tail completes
TEST(ZmpPreview, PreviewGainsDecayAndSumToMinusGx) {
  for (const auto& [T, N] : {std::pair{0.005, 320}, std::pair{0.001, 1600}}) {
    const ZmpPreviewGains g = designZmpPreview(humanoidDef(T, N));
    const ZmpPreviewGains g2 = designZmpPreview(humanoidDef(T, 2 * N));
    ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
    ASSERT_EQ(g2.status, ZmpPreviewStatus::Ok);
    const double largest = g.Gd.cwiseAbs().maxCoeff();
    EXPECT_LT(std::abs(g.Gd(N - 1)), 1e-2 * std::abs(g.Gd(0))) << T;
    EXPECT_NEAR(g.preview_tail_ratio, std::abs(g.Gd(N - 1)) / largest, 1e-15);
    EXPECT_LT(g.preview_tail_ratio, 1e-2);
    EXPECT_LT(g2.preview_tail_ratio, 1e-4);  // the decay is geometric: squared at 2 N
    // the same DARE; the first N gains of the long window are the short window's
    EXPECT_EQ(g.Gi, g2.Gi);
    EXPECT_EQ(g.Gx, g2.Gx);
    EXPECT_EQ(g2.Gd.head(N), g.Gd);
    // Gx(1) + sum_{j<=N} Gd(j) + Gd_tail = 0, and the tail is what the next N gains add up to
    EXPECT_NEAR(g.Gx(0) + g.Gd.sum() + g.Gd_tail, 0.0, 1e-10 * g.Gx(0)) << T;
    EXPECT_NEAR(g.Gd_tail, g2.Gd.tail(N).sum() + g2.Gd_tail, 1e-10 * g.Gx(0)) << T;
    EXPECT_LT(std::abs(g2.Gd_tail), 1e-2 * std::abs(g.Gd_tail));
    // all the preview gains pull the same way: every one is negative
    EXPECT_LT(g2.Gd.maxCoeff(), 0.0);
    // At's first column is [1 0 0 0]^T, so Gi = K [1 0 0 0]^T = -Gd(1)
    EXPECT_NEAR(g.Gd(0), -g.Gi, 1e-12 * g.Gi);
  }
}

// A 0.1 m step of the reference, 1.8 s ahead, against the optimum computed without the
// Riccati equation.
// Derivation. The optimal law with the whole future known is the increment law of the header
// with an infinite preview. Summed from rest (x_{-1} = 0, u_{-1} = 0, E_{-1} = 0) it is
//     u_k = -Gi E_k - Gx x_k + f_k,   f_k = -sum_{j>=1} Gd(j) r_{k+j} + sum_{j>=1} Gd(j) r_{j-1},
// while the law under test has f_k = -sum_{j<=N} Gd(j) r_{k+j} (its E starts at 0 at the
// origin). The two share the feedback, so their ZMPs differ by the closed loop's response to
// df = f_opt - f_law (ClosedLoop above), exactly:
//     p_opt - p_law = h * df,   |p_opt - p_law| <= ||h||_1 sup |df|.
// The infinite sums close with a long design's gains and Gd_tail (the reference is constant
// after the step). So the ZMP error of the law is bounded by the optimum's plus the tail's:
//     |e_law,k| <= |e_opt,k| + ||h||_1 sup_k |df_k|,
// and the convolution predicts the whole difference, up to the batch's finite horizon
// (whose end pulls back on the solution, fading by rho = 0.98 per sample towards the step)
// and the least-squares rounding.
TEST(ZmpPreview, StepFollowsTheOptimumWithinTheCutTail) {
  const ZmpPreviewDef def = humanoidDef();
  const ZmpPreviewGains g = designZmpPreview(def);
  ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
  const int N = def.preview_samples;
  const double d = 0.1;                 // [m]
  const int ks = N + 40;                // the step enters the window at k = 40
  const int K = ks + 300;               // compared samples: 1.5 s after the step
  const int H = ks + 500;               // the batch horizon, 1 s beyond the comparison
  const Reference ref = [&](int k) { return Eigen::Vector2d(k >= ks ? d : 0.0, 0.0); };
  const Eigen::Matrix2Xd r2 = sampled(ref, K, N + 1);
  const Trace law = simulate(g, initialZmpPreviewState(g, Eigen::Vector2d::Zero()), r2, K + 1);

  std::vector<double> r(H + 1);
  for (int k = 0; k <= H; ++k) r[k] = ref(k)(0);
  double J_opt = 0.0;
  const std::vector<double> p_opt = batchOptimum(def, r, H, &J_opt);

  // the infinite-preview feed-forward from a design whose window reaches past the step
  const ZmpPreviewGains g_long = designZmpPreview(humanoidDef(def.period, ks + 10));
  ASSERT_EQ(g_long.status, ZmpPreviewStatus::Ok);
  const auto feedForward = [&](const ZmpPreviewGains& gg, int k, bool closed) {
    double s = 0.0;
    for (int j = 1; j <= gg.Gd.size(); ++j) s += gg.Gd(j - 1) * (k + j >= ks ? d : 0.0);
    return closed ? s + gg.Gd_tail * d : s;
  };
  const double history = feedForward(g_long, -1, true);
  std::vector<double> df(K);
  double df_max = 0.0;
  for (int k = 0; k < K; ++k) {
    df[k] = -feedForward(g_long, k, true) + history + feedForward(g, k, false);
    df_max = std::max(df_max, std::abs(df[k]));
  }
  const ClosedLoop cl = closedLoop(g);
  const std::vector<double> dp = response(cl, df);
  const double bound = l1Norm(cl) * df_max;

  double e_law_max = 0.0, e_opt_max = 0.0, mismatch = 0.0, dp_max = 0.0;
  for (int k = 1; k <= K; ++k) {
    const double e_law = law.p[k](0) - r[k];
    const double e_opt = p_opt[k] - r[k];
    e_law_max = std::max(e_law_max, std::abs(e_law));
    e_opt_max = std::max(e_opt_max, std::abs(e_opt));
    dp_max = std::max(dp_max, std::abs(dp[k]));
    mismatch = std::max(mismatch, std::abs(p_opt[k] - law.p[k](0) - dp[k]));
    EXPECT_LE(std::abs(e_law), std::abs(e_opt) + bound) << k;
    EXPECT_EQ(law.p[k](1), 0.0);  // the axes are decoupled
  }
  EXPECT_LT(mismatch, 1e-8);  // measured 5e-10
  EXPECT_LE(dp_max, bound);
  // the numbers: the ZMP cannot jump, so the sample of the step sees 38 % of it; the cut
  // tail moves the ZMP by at most 0.6 mm; the bound says 1.3 cm
  EXPECT_NEAR(e_law_max, 0.0383, 0.0005);
  EXPECT_NEAR(e_opt_max, e_law_max, 1e-5);
  EXPECT_LT(dp_max, 6e-4);
  EXPECT_LT(bound, 0.015);
  // the law's cost is the optimum's, 0.2 % more for the cut window
  const double J_law = cost(def, law, r2, 0);
  EXPECT_GE(J_law, J_opt * (1.0 - 1e-6));
  EXPECT_LT(J_law, J_opt * 1.005);
}

// integral action: a step on each axis, and a constant bias of the jerk the cart receives; the
// error vanishes, and the integrator ends exactly where it cancels the bias, Gi dE = bias
TEST(ZmpPreview, IntegralActionRemovesSteadyStateErrorAndAConstantDisturbance) {
  const ZmpPreviewDef def = humanoidDef();
  const ZmpPreviewGains g = designZmpPreview(def);
  ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
  const int N = def.preview_samples;
  const Eigen::Vector2d target(0.1, -0.05);
  const Reference ref = [&](int k) -> Eigen::Vector2d {
    return k >= 100 ? target : Eigen::Vector2d::Zero();
  };
  const int K = 1600;  // 8 s
  const Eigen::Matrix2Xd r = sampled(ref, K, N + 1);
  const Eigen::Vector2d bias(3.0, -2.0);  // [m/s^3]
  const ZmpPreviewState s0 = initialZmpPreviewState(g, Eigen::Vector2d::Zero());
  const Trace clean = simulate(g, s0, r, K);
  const Trace biased = simulate(g, s0, r, K, bias);
  EXPECT_LT((clean.p.back() - target).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((biased.p.back() - target).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((biased.c.back() - target).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT(biased.last.x_W.bottomRows(2).cwiseAbs().maxCoeff(), 1e-9);  // at rest
  const Eigen::Vector2d dE = biased.last.error_sum - clean.last.error_sum;
  EXPECT_NEAR(g.Gi * dE(0), bias(0), 1e-8);
  EXPECT_NEAR(g.Gi * dE(1), bias(1), 1e-8);
  // the bias did push the ZMP off on the way (so the test sees the integrator work)
  double worst = 0.0;
  for (int k = 0; k < K; ++k) worst = std::max(worst, (biased.p[k] - clean.p[k]).norm());
  EXPECT_GT(worst, 1e-5);
}

// Translation invariance: started at rest on its reference far from the origin, the CoM
// does not move. Started with E = 0 instead, it gets the jerk Gd_tail p (zmp_preview.hpp):
// 1.3 m from the origin, 328 m/s^3, an excursion of centimetres.
TEST(ZmpPreview, CoMAtRestOnItsReferenceStaysAtRestAnywhere) {
  const ZmpPreviewGains g = designZmpPreview(humanoidDef());
  ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
  const int N = static_cast<int>(g.Gd.size());
  const Eigen::Vector2d p0(1.3, -0.7);
  const Eigen::Matrix2Xd r = sampled([&](int) { return p0; }, 1000, N + 1);
  const ZmpPreviewState s0 = initialZmpPreviewState(g, p0);
  EXPECT_EQ(s0.x_W.row(0).transpose(), p0);
  EXPECT_EQ(s0.x_W.bottomRows(2), (Eigen::Matrix<double, 2, 2>::Zero()));
  EXPECT_EQ(s0.jerk_W, Eigen::Vector2d::Zero());
  const Trace still = simulate(g, s0, r, 1000);
  double drift = 0.0, jerk = 0.0;
  for (int k = 0; k < 1000; ++k) {
    drift = std::max(drift, (still.c[k] - p0).cwiseAbs().maxCoeff());
    jerk = std::max(jerk, still.u[k].cwiseAbs().maxCoeff());
  }
  EXPECT_LT(drift, 1e-12);
  EXPECT_LT(jerk, 1e-7);  // Gi E and Gx x cancel to rounding of terms ~1e5

  ZmpPreviewState naive = s0;
  naive.error_sum.setZero();
  const Trace kicked = simulate(g, naive, r, 1000);
  EXPECT_NEAR(kicked.u[0](0), g.Gd_tail * p0(0), 1e-6 * std::abs(g.Gd_tail));
  double excursion = 0.0;
  for (int k = 0; k < 1000; ++k) excursion = std::max(excursion, std::abs(kicked.p[k](0) - p0(0)));
  EXPECT_GT(excursion, 0.05);
}

// A walking-like reference: the ZMP alternates between the feet at +-0.1 m (y) every 1.1 s and
// steps 0.15 m forward (x) at each switch, 12 steps.
// Prediction of the RMSE: the law is linear and time invariant, so the error is the sum of
// the errors of each switch alone; each switch of size D enters the window at its edge, as
// an isolated step does, and its error is concentrated at the switch (the ZMP cannot jump, and
// the lead and lag fade by 0.98 per sample), so the cross terms of neighbouring switches, 1.1 s
// apart, vanish. Over half periods of M samples centred on switches of size D,
//     RMSE = D sqrt(E1 / M),   E1 = sum_k e_k^2 of an isolated unit step = 0.384 m^2,
// 8.35 mm sideways (D = 0.2 m) and 6.26 mm forward (D = 0.15 m); both measured within 0.03 %.
// The CoM, a low-pass image of the ZMP, stays inside the band the feet span.
TEST(ZmpPreview, WalkingReferenceIsTrackedWithThePredictedRmse) {
  const ZmpPreviewDef def = humanoidDef();
  const ZmpPreviewGains g = designZmpPreview(def);
  ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
  const int N = def.preview_samples;
  const int M = 220, k0 = 100, periods = 6, K = k0 + 2 * M * periods + 400;
  const Reference walk = [&](int k) -> Eigen::Vector2d {
    if (k < k0) return Eigen::Vector2d::Zero();
    const int step = std::min((k - k0) / M, 2 * periods);
    const double y = step == 2 * periods ? 0.0 : (step % 2 == 0 ? 0.1 : -0.1);
    return Eigen::Vector2d(0.15 * (step + 1), y);
  };
  const Eigen::Matrix2Xd r = sampled(walk, K, N + 1);
  const Trace w = simulate(g, initialZmpPreviewState(g, Eigen::Vector2d::Zero()), r, K);

  // the isolated unit step, entering the window at its edge
  const int ks = N + 40;
  const Eigen::Matrix2Xd r1 =
      sampled([&](int k) { return Eigen::Vector2d(k >= ks ? 1.0 : 0.0, 0.0); }, ks + 400, N + 1);
  const Trace one = simulate(g, initialZmpPreviewState(g, Eigen::Vector2d::Zero()), r1, ks + 400);
  double E1 = 0.0;
  for (int k = 0; k < ks + 400; ++k) E1 += std::pow(one.p[k](0) - r1(0, k), 2);

  std::vector<double> ex, ey;
  // half periods centred on the switches 2..11, all of full size (each with its lead and lag)
  for (int k = k0 + 2 * M - M / 2; k < k0 + 2 * M * periods - M / 2; ++k) {
    ex.push_back(w.p[k](0) - r(0, k));
    ey.push_back(w.p[k](1) - r(1, k));
  }
  const double rmse_y = rms(ey), rmse_x = rms(ex);
  const double predicted_y = 0.2 * std::sqrt(E1 / M), predicted_x = 0.15 * std::sqrt(E1 / M);
  EXPECT_NEAR(predicted_y, 0.00835, 0.0001);
  EXPECT_NEAR(rmse_y, predicted_y, 0.005 * predicted_y);
  EXPECT_NEAR(rmse_x, predicted_x, 0.005 * predicted_x);

  double c_y_max = 0.0;
  for (int k = 0; k < K; ++k) c_y_max = std::max(c_y_max, std::abs(w.c[k](1)));
  EXPECT_LT(c_y_max, 0.1);
  EXPECT_GT(c_y_max, 0.05);  // it does sway towards each foot
  // it ends at rest on the last reference
  EXPECT_LT((w.p.back() - r.col(K - 1)).cwiseAbs().maxCoeff(), 1e-6);
}

// Twice the window: the same feedback, the feed-forward grows by
// df_k = -sum_{j=N+1..2N} Gd(j) r_{k+j}, so |p_2N - p_N| <= ||h||_1 sup |df| (as above),
// and the tracking hardly changes. The sway starts after both windows have seen only the
// standing reference, so that every switch enters both windows at their edges.
TEST(ZmpPreview, DoublingTheWindowChangesLittle) {
  const ZmpPreviewDef def = humanoidDef();
  const ZmpPreviewGains g = designZmpPreview(def);
  const ZmpPreviewGains g2 = designZmpPreview(humanoidDef(def.period, 2 * def.preview_samples));
  ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
  ASSERT_EQ(g2.status, ZmpPreviewStatus::Ok);
  const int N = def.preview_samples;
  const int M = 220, k0 = 2 * N + 40, K = k0 + 12 * M;
  const Reference walk = [&](int k) {
    return Eigen::Vector2d(0.0, k < k0 ? 0.0 : (((k - k0) / M) % 2 == 0 ? 0.1 : -0.1));
  };
  const Eigen::Matrix2Xd r = sampled(walk, K, 2 * N + 1);
  const Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  const Trace a = simulate(g, initialZmpPreviewState(g, origin), r, K);
  const Trace b = simulate(g2, initialZmpPreviewState(g2, origin), r, K);

  std::vector<double> df(K, 0.0);
  double df_max = 0.0;
  for (int k = 0; k < K; ++k) {
    for (int j = N + 1; j <= 2 * N; ++j) df[k] -= g2.Gd(j - 1) * r(1, k + j);
    df_max = std::max(df_max, std::abs(df[k]));
  }
  const ClosedLoop cl = closedLoop(g);
  const std::vector<double> dp = response(cl, df);
  double dp_max = 0.0, mismatch = 0.0;
  for (int k = 0; k < K; ++k) {
    dp_max = std::max(dp_max, std::abs(b.p[k](1) - a.p[k](1)));
    mismatch = std::max(mismatch, std::abs(b.p[k](1) - a.p[k](1) - dp[k]));
  }
  EXPECT_LT(mismatch, 1e-12);
  EXPECT_LE(dp_max, l1Norm(cl) * df_max);
  // 1.4 mm at the switches of 0.2 m (as the isolated step: 0.5 mm per 0.1 m)
  EXPECT_LT(dp_max, 2e-3);
  std::vector<double> ea, eb;
  for (int k = k0; k < K; ++k) {
    ea.push_back(a.p[k](1) - r(1, k));
    eb.push_back(b.p[k](1) - r(1, k));
  }
  EXPECT_NEAR(rms(eb), rms(ea), 0.01 * rms(ea));
}

// a 1 kHz loop reading a 5 ms preview: the cubic of each period ends where the next begins
TEST(ZmpPreview, InterpolatedReferenceIsContinuousAcrossPeriods) {
  const ZmpPreviewDef def = humanoidDef();
  const ZmpPreviewGains g = designZmpPreview(def);
  ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
  const int N = def.preview_samples;
  const Reference walk = [&](int k) {
    return Eigen::Vector2d(0.15 * (k / 220), (k / 220) % 2 == 0 ? 0.1 : -0.1);
  };
  const Eigen::Matrix2Xd r = sampled(walk, 1000, N + 1);
  ZmpPreviewState s = initialZmpPreviewState(g, Eigen::Vector2d::Zero());
  const double T = def.period;
  double jump_p = 0.0, jump_v = 0.0, jump_a = 0.0, speed = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const ComZmp2 end = zmpPreviewReferenceAt(g, s, T);
    stepZmpPreview(g, s, r.middleCols(k, N + 1));
    const ComZmp2 start = zmpPreviewReferenceAt(g, s, 0.0);
    if (k > 0) {
      jump_p = std::max(jump_p, (start.p_WCom - end.p_WCom).cwiseAbs().maxCoeff());
      jump_v = std::max(jump_v, (start.v_WCom - end.v_WCom).cwiseAbs().maxCoeff());
      jump_a = std::max(jump_a, (start.a_WCom - end.a_WCom).cwiseAbs().maxCoeff());
    }
    // the start of the period is the sample, and its ZMP the model's
    EXPECT_EQ(start.p_WCom, s.x_W.row(0).transpose());
    EXPECT_EQ(start.v_WCom, s.x_W.row(1).transpose());
    EXPECT_NEAR(start.p_WZmp(1), cartTableZmp(g.model, s.x_W.col(1)), 1e-15);
    // the 1 ms reads in between: positions move by at most v dt, velocities by a dt
    ComZmp2 previous = start;
    for (int i = 1; i <= 5; ++i) {
      const ComZmp2 now = zmpPreviewReferenceAt(g, s, i * 0.001);
      speed = std::max(speed, now.v_WCom.norm());
      EXPECT_LE((now.p_WCom - previous.p_WCom).norm(),
                0.001 * std::max(now.v_WCom.norm(), previous.v_WCom.norm()) + 1e-6);
      previous = now;
    }
  }
  EXPECT_LT(jump_p, 1e-12);
  EXPECT_LT(jump_v, 1e-12);
  EXPECT_LT(jump_a, 1e-12);
  EXPECT_GT(speed, 0.1);  // the CoM did move
  // a clock that rounds past the period's ends reads the ends
  const ComZmp2 at_end = zmpPreviewReferenceAt(g, s, T);
  EXPECT_EQ(zmpPreviewReferenceAt(g, s, T + 1e-12).p_WCom, at_end.p_WCom);
  EXPECT_EQ(zmpPreviewReferenceAt(g, s, -1e-12).p_WCom, zmpPreviewReferenceAt(g, s, 0.0).p_WCom);
}

TEST(ZmpPreview, FailedDareIsAStatusAndStepChecksItsInputs) {
  ZmpPreviewDef def = humanoidDef();
  def.riccati.max_iterations = 1;
  const ZmpPreviewGains bad = designZmpPreview(def);
  EXPECT_EQ(bad.status, ZmpPreviewStatus::RiccatiFailed);
  EXPECT_EQ(bad.dare.status, DareStatus::NotConverged);
  EXPECT_NE(bad.message.find("DARE"), std::string::npos) << bad.message;
  EXPECT_NE(bad.message.find("not_converged"), std::string::npos) << bad.message;
  EXPECT_STREQ(toString(bad.status), "riccati_failed");
  const int N = def.preview_samples;
  Eigen::Matrix2Xd window = Eigen::Matrix2Xd::Zero(2, N + 1);
  ZmpPreviewState s;
  EXPECT_THROW(stepZmpPreview(bad, s, window), std::invalid_argument);
  EXPECT_THROW(initialZmpPreviewState(bad, Eigen::Vector2d::Zero()), std::invalid_argument);

  const ZmpPreviewGains g = designZmpPreview(humanoidDef());
  ASSERT_EQ(g.status, ZmpPreviewStatus::Ok);
  s = initialZmpPreviewState(g, Eigen::Vector2d::Zero());
  EXPECT_NO_THROW(stepZmpPreview(g, s, window));
  const Eigen::Matrix2Xd short_window = Eigen::Matrix2Xd::Zero(2, N);
  EXPECT_THROW(stepZmpPreview(g, s, short_window), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
