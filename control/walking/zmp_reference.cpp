#include "control/walking/zmp_reference.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "control/walking/footstep_checks.hpp"

namespace pushsim::control {
namespace {

// one phase of the reference: a move from `from` to `to` over [t_begin, t_begin + duration)
struct Segment {
  Eigen::Vector2d from;
  Eigen::Vector2d delta;  // to - from
  double t_begin;
  double duration;
  bool moving;
};

Segment segmentOf(const GaitPhase& p, const ZmpReferenceDef& def) {
  Segment s;
  s.from = zmpPointOf(def, p.sole, p.weight_from);
  s.moving = !p.standing && p.weight_from != p.weight_to;
  s.delta = s.moving ? Eigen::Vector2d(zmpPointOf(def, p.sole, p.weight_to) - s.from)
                     : Eigen::Vector2d::Zero();
  s.t_begin = p.t_begin;
  s.duration = p.duration();
  return s;
}

double progress(const Segment& seg, double t) {
  return std::clamp((t - seg.t_begin) / seg.duration, 0.0, 1.0);
}

Eigen::Vector2d valueAt(const Segment& seg, ZmpTransfer shape, double t) {
  if (!seg.moving) return seg.from;
  return seg.from + transferShape(shape, progress(seg, t)) * seg.delta;
}

}  // namespace

void validateZmpReferenceDef(const ZmpReferenceDef& def, const SoleRectangle& sole) {
  const Eigen::Vector2d& p = def.p_SZmp;
  if (!p.allFinite()) throw std::invalid_argument("p_SZmp: must be finite");
  // the right sole uses the mirrored point, so both signs of y must fit
  if (p.x() < sole.x_min || p.x() > sole.x_max || std::abs(p.y()) > sole.y_max ||
      -std::abs(p.y()) < sole.y_min) {
    throw std::invalid_argument("p_SZmp: (" + formatNumber(p.x()) + ", " + formatNumber(p.y()) +
                                ") m lies outside the sole x [" + formatNumber(sole.x_min) + ", " +
                                formatNumber(sole.x_max) + "], y [" + formatNumber(sole.y_min) +
                                ", " + formatNumber(sole.y_max) + "] m (or its mirror image)");
  }
}

double transferShape(ZmpTransfer shape, double s) {
  s = std::clamp(s, 0.0, 1.0);
  switch (shape) {
    case ZmpTransfer::Smoothstep: return s * s * (3.0 - 2.0 * s);
    case ZmpTransfer::Quintic: return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  }
  return s;
}

double transferSlope(ZmpTransfer shape, double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double u = s * (1.0 - s);
  switch (shape) {
    case ZmpTransfer::Smoothstep: return 6.0 * u;
    case ZmpTransfer::Quintic: return 30.0 * u * u;
  }
  return 1.0;
}

Eigen::Vector2d zmpPoint(const ZmpReferenceDef& def, const SolePose2& X_WS, Side side) {
  const Eigen::Vector2d p_S(def.p_SZmp.x(), side == Side::Left ? def.p_SZmp.y() : -def.p_SZmp.y());
  return X_WS.toWorld(p_S);
}

Eigen::Vector2d zmpPointOf(const ZmpReferenceDef& def, const SolePose2 sole[2], WeightBearing w) {
  switch (w) {
    case WeightBearing::Left: return zmpPoint(def, sole[index(Side::Left)], Side::Left);
    case WeightBearing::Right: return zmpPoint(def, sole[index(Side::Right)], Side::Right);
    case WeightBearing::Both: break;
  }
  return 0.5 * (zmpPoint(def, sole[index(Side::Left)], Side::Left) +
                zmpPoint(def, sole[index(Side::Right)], Side::Right));
}

Eigen::Vector2d zmpReferenceAt(const GaitTimeline& timeline, const ZmpReferenceDef& def, double t) {
  const GaitPhase& p = timeline.phases[phaseIndexAt(timeline, t)];
  return valueAt(segmentOf(p, def), def.transfer, t);
}

Eigen::Vector2d zmpReferenceRateAt(const GaitTimeline& timeline, const ZmpReferenceDef& def,
                                   double t) {
  const Segment seg = segmentOf(timeline.phases[phaseIndexAt(timeline, t)], def);
  if (!seg.moving) return Eigen::Vector2d::Zero();
  return transferSlope(def.transfer, progress(seg, t)) / seg.duration * seg.delta;
}

void zmpReferenceWindow(const GaitTimeline& timeline, const ZmpReferenceDef& def, double t0,
                        double T, Eigen::Ref<Eigen::Matrix2Xd> out) {
  assert(T > 0.0);
  const std::vector<GaitPhase>& ph = timeline.phases;
  const int last = static_cast<int>(ph.size()) - 1;
  int i = phaseIndexAt(timeline, t0);
  Segment seg = segmentOf(ph[i], def);
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    // the same time and the same boundary rule as zmpReferenceAt, phase by phase
    const double t = t0 + static_cast<double>(j) * T;
    if (i < last && t >= ph[i + 1].t_begin) {
      do {
        ++i;
      } while (i < last && t >= ph[i + 1].t_begin);
      seg = segmentOf(ph[i], def);
    }
    out.col(j) = valueAt(seg, def.transfer, t);
  }
}

}  // namespace pushsim::control
