#include "control/controller/reference_motion.hpp"

#include <cmath>
#include <numbers>

namespace pushsim::control {

void referenceAt(const Model& model, const std::vector<JointMotion>& motions,
                 const Eigen::VectorXd& q0, double t, Eigen::VectorXd& q_ref,
                 Eigen::VectorXd& v_ref) {
  q_ref = q0;
  v_ref.setZero(model.nv);
  for (const JointMotion& m : motions) {
    const double s = t - m.start;
    if (s <= 0.0) continue;
    const double w = 2.0 * std::numbers::pi * m.frequency;
    const double period = 1.0 / m.frequency;
    // envelope e(s) = (1 - cos(pi s / T)) / 2 over the first period T, then 1
    double e = 1.0, de = 0.0;
    if (s < period) {
      e = 0.5 * (1.0 - std::cos(std::numbers::pi * s / period));
      de = 0.5 * std::numbers::pi / period * std::sin(std::numbers::pi * s / period);
    }
    q_ref[7 + m.joint] += m.amplitude * e * std::sin(w * s);
    v_ref[6 + m.joint] += m.amplitude * (de * std::sin(w * s) + e * w * std::cos(w * s));
  }
}

}  // namespace pushsim::control
