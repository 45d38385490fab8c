#include "control/walking/zmp_preview.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

void requirePositive(double value, const char* field) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("ZmpPreviewDef.") + field +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

constexpr int kMaxPreviewSamples = 1000000;

}  // namespace

ZmpPreviewDef defaultZmpPreviewDef() { return ZmpPreviewDef{}; }

int previewSamplesFor(double horizon, double period) {
  if (!(std::isfinite(horizon) && horizon > 0.0 && std::isfinite(period) && period > 0.0)) {
    throw std::invalid_argument("previewSamplesFor: horizon and period must be finite and > 0");
  }
  const double samples = horizon / period;
  if (!(samples < static_cast<double>(kMaxPreviewSamples))) {
    throw std::invalid_argument("previewSamplesFor: horizon / period exceeds " +
                                std::to_string(kMaxPreviewSamples) + " samples");
  }
  return static_cast<int>(std::lround(samples));
}

void validateZmpPreviewDef(const ZmpPreviewDef& def) {
  requirePositive(def.com_height, "com_height");
  requirePositive(def.period, "period");
  requirePositive(def.zmp_error_weight, "zmp_error_weight");
  requirePositive(def.jerk_change_weight, "jerk_change_weight");
  requirePositive(def.gravity, "gravity");
  if (def.preview_samples < 1 || def.preview_samples > kMaxPreviewSamples) {
    throw std::invalid_argument("ZmpPreviewDef.preview_samples must be in [1, " +
                                std::to_string(kMaxPreviewSamples) + "], got " +
                                std::to_string(def.preview_samples));
  }
}

const char* toString(ZmpPreviewStatus status) {
  switch (status) {
    case ZmpPreviewStatus::Ok: return "ok";
    case ZmpPreviewStatus::RiccatiFailed: return "riccati_failed";
  }
  return "unknown";
}

ZmpPreviewGains designZmpPreview(const ZmpPreviewDef& def) {
  validateZmpPreviewDef(def);
  ZmpPreviewGains g;
  g.def = def;
  g.model = makeCartTable(def.com_height, def.period, def.gravity);
  const CartTable& m = g.model;

  // the augmented system on [e_k; x_k - x_{k-1}] with the input u_k - u_{k-1}
  g.A_aug.setZero();
  g.A_aug(0, 0) = 1.0;
  g.A_aug.block<1, 3>(0, 1) = m.C * m.A;
  g.A_aug.block<3, 3>(1, 1) = m.A;
  g.B_aug(0) = m.C * m.B;
  g.B_aug.tail<3>() = m.B;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = def.zmp_error_weight;
  const Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Constant(def.jerk_change_weight);

  g.dare = solveDare(g.A_aug, g.B_aug, Q, R, def.riccati);
  g.spectral_radius = g.dare.spectral_radius;
  if (g.dare.status != DareStatus::Ok) {
    g.status = ZmpPreviewStatus::RiccatiFailed;
    g.message = std::string("the DARE of the preview system failed (") +
                toString(g.dare.status) + "): " + g.dare.message;
    return g;
  }
  const Eigen::Matrix4d P = g.dare.P;
  const Eigen::RowVector4d K = g.dare.K;
  g.Gi = K(0);
  g.Gx = K.tail<3>();

  // Gd(j) = -S^-1 Bt^T (Ac^T)^(j-1) P [1 0 0 0]^T, one product by Ac^T per sample; the tail
  // -S^-1 Bt^T (Ac^T)^N_L P At e2 (header) rides along
  const double S = def.jerk_change_weight + g.B_aug.dot(P * g.B_aug);
  const Eigen::Matrix4d AcT = (g.A_aug - g.B_aug * K).transpose();
  g.Gd.resize(def.preview_samples);
  Eigen::Vector4d v = P.col(0);
  Eigen::Vector4d w = P * g.A_aug.col(1);
  double largest = 0.0;
  for (int j = 0; j < def.preview_samples; ++j) {
    g.Gd(j) = -g.B_aug.dot(v) / S;
    largest = std::max(largest, std::abs(g.Gd(j)));
    v = AcT * v;
    w = AcT * w;
  }
  g.Gd_tail = -g.B_aug.dot(w) / S;
  g.preview_tail_ratio = largest > 0.0 ? std::abs(g.Gd(def.preview_samples - 1)) / largest : 0.0;
  g.status = ZmpPreviewStatus::Ok;
  return g;
}

ZmpPreviewState initialZmpPreviewState(const ZmpPreviewGains& gains, const Eigen::Vector2d& p_WCom) {
  if (gains.status != ZmpPreviewStatus::Ok) {
    throw std::invalid_argument("initialZmpPreviewState: the gains are not usable (status " +
                                std::string(toString(gains.status)) + ")");
  }
  ZmpPreviewState s;
  s.x_W.row(0) = p_WCom.transpose();
  // where the incremental law, started at rest, holds the summed one (header)
  s.error_sum = (gains.Gd_tail / gains.Gi) * p_WCom;
  return s;
}

Eigen::Vector2d stepZmpPreview(const ZmpPreviewGains& gains, ZmpPreviewState& state,
                               const Eigen::Ref<const Eigen::Matrix2Xd>& p_ref_W) {
  if (gains.status != ZmpPreviewStatus::Ok) {
    throw std::invalid_argument("stepZmpPreview: the gains are not usable (status " +
                                std::string(toString(gains.status)) + ")");
  }
  const Eigen::Index n = gains.Gd.size();
  if (p_ref_W.cols() != n + 1) {
    throw std::invalid_argument("stepZmpPreview: p_ref_W needs N_L + 1 = " +
                                std::to_string(n + 1) + " columns, got " +
                                std::to_string(p_ref_W.cols()));
  }
  const CartTable& m = gains.model;
  // the end of the current period starts the new one
  const Eigen::Matrix<double, 3, 2> x = m.A * state.x_W + m.B * state.jerk_W.transpose();
  const Eigen::Vector2d p = (m.C * x).transpose();
  state.error_sum += p - p_ref_W.col(0);
  // the preview sum, column by column (no temporary)
  Eigen::Vector2d preview = Eigen::Vector2d::Zero();
  for (Eigen::Index j = 0; j < n; ++j) preview += gains.Gd(j) * p_ref_W.col(j + 1);
  const Eigen::Vector2d u = -gains.Gi * state.error_sum - (gains.Gx * x).transpose() - preview;
  state.x_W = x;
  state.jerk_W = u;
  return u;
}

ComZmp2 zmpPreviewReferenceAt(const ZmpPreviewGains& gains, const ZmpPreviewState& state,
                              double tau) {
  const double t = std::clamp(tau, 0.0, gains.model.period);
  ComZmp2 out;
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d x = cartTableStateAt(state.x_W.col(a), state.jerk_W(a), t);
    out.p_WCom(a) = x(0);
    out.v_WCom(a) = x(1);
    out.a_WCom(a) = x(2);
    out.p_WZmp(a) = cartTableZmp(gains.model, x);
  }
  return out;
}

}  // namespace pushsim::control
