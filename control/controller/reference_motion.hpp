#pragma once
// Scripted motions of the reference posture, e.g. the upper-body disturbance of thesis
// sec. 3.5.2: the torso joint swings sinusoidally while the legs balance.
#include <Eigen/Core>
#include <vector>

#include "control/model/model.hpp"

namespace pushsim::control {

/// q_ref[joint](t) = q0[joint] + amplitude sin(2 pi frequency (t - start)) for t >= start,
/// ramped in over the first period by a smooth envelope so the reference velocity starts at 0.
struct JointMotion {
  int joint = 0;           // joint index
  double amplitude = 0.0;  // [rad]
  double frequency = 0.0;  // [Hz], > 0
  double start = 0.0;      // [s]
};

/// Writes the moving reference at time t into q_ref (size nq) and its rate into v_ref (nv),
/// starting from q0. Joints without a motion keep q0 and zero rate. No allocation.
void referenceAt(const Model& model, const std::vector<JointMotion>& motions,
                 const Eigen::VectorXd& q0, double t, Eigen::VectorXd& q_ref,
                 Eigen::VectorXd& v_ref);

}  // namespace pushsim::control
