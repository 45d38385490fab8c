#include "control/walking/swing_retarget.hpp"

#include <algorithm>
#include <cmath>

namespace pushsim::control {

SwingRetarget retargetSwing(const SwingReference& now, double t, const SolePose2& to, double t1) {
  SwingRetarget r;
  r.active = true;
  r.t0 = t;
  r.t1 = t1;
  const double D = t1 - t;
  const double p0[3] = {now.p_W.x(), now.p_W.y(), now.yaw};
  const double v0[3] = {now.v_W.x(), now.v_W.y(), now.yaw_rate};
  const double a0[3] = {now.a_W.x(), now.a_W.y(), now.yaw_acc};
  const double pf[3] = {to.p_W.x(), to.p_W.y(), now.yaw + wrapAngle(to.yaw - now.yaw)};
  r.to = SolePose2{to.p_W, pf[2]};
  // the quintic with p, v, a at s = 0 and p_f, 0, 0 at s = D
  for (int i = 0; i < 3; ++i) {
    const double h = pf[i] - p0[i];
    r.c(i, 0) = p0[i];
    r.c(i, 1) = v0[i];
    r.c(i, 2) = 0.5 * a0[i];
    r.c(i, 3) = (20.0 * h - 12.0 * v0[i] * D - 3.0 * a0[i] * D * D) / (2.0 * D * D * D);
    r.c(i, 4) = (-30.0 * h + 16.0 * v0[i] * D + 3.0 * a0[i] * D * D) / (2.0 * D * D * D * D);
    r.c(i, 5) = (12.0 * h - 6.0 * v0[i] * D - a0[i] * D * D) / (2.0 * D * D * D * D * D);
  }
  return r;
}

void applySwingRetarget(const SwingRetarget& r, double t, SwingReference& ref) {
  if (!r.active || t < r.t0) return;
  double p[3], v[3], a[3];
  if (t >= r.t1) {
    p[0] = r.to.p_W.x();
    p[1] = r.to.p_W.y();
    p[2] = r.to.yaw;
    for (int i = 0; i < 3; ++i) v[i] = a[i] = 0.0;
  } else {
    const double s = t - r.t0;
    for (int i = 0; i < 3; ++i) {
      const auto& c = r.c.row(i);
      p[i] = c(0) + s * (c(1) + s * (c(2) + s * (c(3) + s * (c(4) + s * c(5)))));
      v[i] = c(1) + s * (2.0 * c(2) + s * (3.0 * c(3) + s * (4.0 * c(4) + s * 5.0 * c(5))));
      a[i] = 2.0 * c(2) + s * (6.0 * c(3) + s * (12.0 * c(4) + s * 20.0 * c(5)));
    }
  }
  ref.p_W.x() = p[0];
  ref.p_W.y() = p[1];
  ref.v_W.x() = v[0];
  ref.v_W.y() = v[1];
  ref.a_W.x() = a[0];
  ref.a_W.y() = a[1];
  ref.yaw = wrapAngle(p[2]);
  ref.yaw_rate = v[2];
  ref.yaw_acc = a[2];
}

}  // namespace pushsim::control
