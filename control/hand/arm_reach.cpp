#include "control/hand/arm_reach.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/model/kinematics.hpp"
#include "control/model/so3.hpp"

namespace pushsim::control {

ArmChain makeArmChain(const Model& model, const std::string& hand_frame, const std::string& trunk_frame) {
  ArmChain arm;
  arm.hand_frame = model.findFrame(hand_frame);
  arm.trunk_frame = model.findFrame(trunk_frame);
  if (arm.hand_frame < 0) throw std::invalid_argument("arm: the robot has no hand frame '" + hand_frame + "'");
  if (arm.trunk_frame < 0) throw std::invalid_argument("arm: the robot has no trunk frame '" + trunk_frame + "'");
  // the joints from the hand inwards until the trunk's body
  const int trunk_body = model.frames[static_cast<std::size_t>(arm.trunk_frame)].body;
  bool met_trunk = false;
  for (int b = model.frames[static_cast<std::size_t>(arm.hand_frame)].body; b > 0;
       b = model.bodies[static_cast<std::size_t>(b)].parent) {
    if (b == trunk_body) {
      met_trunk = true;
      break;
    }
    arm.joints.push_back(model.bodies[static_cast<std::size_t>(b)].idx_v - 6);
    arm.bodies.push_back(b);
  }
  if (!met_trunk) {
    throw std::invalid_argument("arm: the hand frame '" + hand_frame + "' is not outwards of the trunk frame '" +
                                trunk_frame + "'");
  }
  if (arm.joints.empty()) {
    throw std::invalid_argument("arm: no joint between '" + trunk_frame + "' and '" + hand_frame + "'");
  }
  std::reverse(arm.joints.begin(), arm.joints.end());
  std::reverse(arm.bodies.begin(), arm.bodies.end());
  for (std::size_t k = 1; k < arm.bodies.size(); ++k) {
    arm.length += model.bodies[static_cast<std::size_t>(arm.bodies[k])].X_PB.translation().norm();
  }
  arm.length += model.frames[static_cast<std::size_t>(arm.hand_frame)].X_BF.translation().norm();
  arm.lower.resize(static_cast<Eigen::Index>(arm.bodies.size()));
  arm.upper.resizeLike(arm.lower);
  for (std::size_t k = 0; k < arm.bodies.size(); ++k) {
    const JointLimits& lim = model.bodies[static_cast<std::size_t>(arm.bodies[k])].limits;
    arm.lower[static_cast<Eigen::Index>(k)] = lim.lower;
    arm.upper[static_cast<Eigen::Index>(k)] = lim.upper;
  }
  return arm;
}

void validateArmReachDef(const ArmReachDef& def) {
  auto positive = [](double x, const char* name) {
    if (!(std::isfinite(x) && x > 0.0)) {
      throw std::invalid_argument(std::string("ArmReachDef.") + name + " must be finite and > 0");
    }
  };
  if (def.max_iterations < 1) throw std::invalid_argument("ArmReachDef.max_iterations must be >= 1");
  if (def.stall_iterations < 1) throw std::invalid_argument("ArmReachDef.stall_iterations must be >= 1");
  if (!(std::isfinite(def.stall_progress) && def.stall_progress >= 0.0)) {
    throw std::invalid_argument("ArmReachDef.stall_progress must be finite and >= 0");
  }
  positive(def.tolerance, "tolerance");
  positive(def.damping, "damping");
  positive(def.max_step, "max_step");
}

namespace {

// the hand's position and its 3 x n Jacobian over the arm's joints at q: the arm's bodies posed
// from the trunk's pose in data (which the arm does not move) by the tree's own per-body update,
// with its fast path for joints about a coordinate axis (docs/hand.md sec. 8)
Eigen::Vector3d armForward(const Model& model, Data& data, const ArmChain& arm, const Eigen::VectorXd& q,
                           Eigen::Matrix3Xd& J) {
  forwardKinematicsBodies(model, data, q, arm.bodies);
  const int n = static_cast<int>(arm.joints.size());
  const Eigen::Isometry3d& X_WHandBody = data.X_WB[static_cast<std::size_t>(arm.bodies.back())];
  const Eigen::Vector3d p_hand =
      X_WHandBody * model.frames[static_cast<std::size_t>(arm.hand_frame)].X_BF.translation();
  for (int k = 0; k < n; ++k) {
    const std::size_t b = static_cast<std::size_t>(arm.bodies[static_cast<std::size_t>(k)]);
    // the rotation about the joint's axis leaves the axis where the joint frame had it
    const int i = data.axis_index[b];
    const Eigen::Vector3d axis_W = i >= 0 ? Eigen::Vector3d(data.axis_sign[b] * data.X_WB[b].linear().col(i))
                                          : Eigen::Vector3d(data.X_WB[b].linear() * model.bodies[b].axis_B);
    J.col(k) = axis_W.cross(p_hand - data.X_WB[b].translation());
  }
  return p_hand;
}

// damped least squares from one start; joints at a limit that the step would push further
// out leave the Jacobian for that step (else the clamp wastes it and the solve stalls)
// data: posed inwards of the arm; on return the arm's bodies are posed at the result's q
ArmReachResult reachFrom(const Model& model, Data& data, const ArmChain& arm, const ArmReachDef& def,
                         const Eigen::VectorXd& q_start, const Eigen::Vector3d& p_WTarget) {
  const int n = static_cast<int>(arm.joints.size());
  const int q0 = model.nq - model.nj;  // joint j is q[q0 + j]
  ArmReachResult out;
  out.q = q_start;
  Eigen::Matrix3Xd J(3, n);  // 3 rows known at compile time: the small products unroll
  const Eigen::VectorXd& lo = arm.lower;
  const Eigen::VectorXd& hi = arm.upper;
  Eigen::VectorXd dq(n);  // allocated once per solve, not per iteration
  double best = std::numeric_limits<double>::infinity();  // the best residual so far [m]
  int best_it = 0;                                         // where it last improved enough
  for (int it = 0;; ++it) {
    const Eigen::Vector3d e = p_WTarget - armForward(model, data, arm, out.q, J);
    out.residual = e.norm();
    out.iterations = it;
    if (out.residual <= def.tolerance) {
      out.reached = true;
      return out;
    }
    if (it == def.max_iterations) return out;
    // stuck: the best residual has not dropped by stall_progress for stall_iterations (the arm
    // on a limit, or its clamped step bouncing between two poses, docs/hand.md sec. 8); the
    // rest of the budget would be spent where it is, so the restart gets its turn now
    if (out.residual < best - def.stall_progress) {
      best = out.residual;
      best_it = it;
    } else if (it - best_it >= def.stall_iterations) {
      return out;
    }
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::Matrix3d A = J * J.transpose() + def.damping * def.damping * Eigen::Matrix3d::Identity();
      dq.noalias() = J.transpose() * (A.inverse() * e);  // 3 x 3 closed form; A is positive definite (lambda > 0)
      bool blocked = false;
      for (int k = 0; k < n; ++k) {
        const double qj = out.q[q0 + arm.joints[static_cast<std::size_t>(k)]];
        if (lo[k] < hi[k] && ((qj <= lo[k] && dq[k] < 0.0) || (qj >= hi[k] && dq[k] > 0.0))) {
          J.col(k).setZero();
          blocked = true;
        }
      }
      if (!blocked) break;
    }
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > def.max_step) dq *= def.max_step / biggest;
    for (int k = 0; k < n; ++k) {
      const int j = arm.joints[static_cast<std::size_t>(k)];
      double& qj = out.q[q0 + j];
      qj += dq[k];
      if (lo[k] < hi[k]) qj = std::clamp(qj, lo[k], hi[k]);
    }
  }
}

}  // namespace

bool withinArmLength(const Model& model, const Data& data, const ArmChain& arm, const ArmReachDef& def,
                     const Eigen::Vector3d& p_W) {
  // the first joint's origin from the trunk's pose: its own angle does not move it
  const Body& first = model.bodies[static_cast<std::size_t>(arm.bodies.front())];
  const Eigen::Isometry3d& X_WP = data.X_WB[static_cast<std::size_t>(first.parent)];
  const Eigen::Vector3d shoulder = X_WP.translation() + X_WP.linear() * first.X_PB.translation();  // updateBody's sum
  return (p_W - shoulder).norm() <= arm.length + def.tolerance;
}

ArmReachResult solveArmReach(const Model& model, Data& data, const ArmChain& arm, const ArmReachDef& def,
                             const Eigen::VectorXd& q, const Eigen::Vector3d& p_WTarget) {
  forwardKinematics(model, data, q);
  return solveArmReachPosed(model, data, arm, def, q, p_WTarget);
}

// the plain solve and its restart. Every return leaves the arm's bodies in data posed at the
// result's q: reachFrom ends on the forward pass of its last iterate, so only the case that
// returns the first start after a restart poses again.
ArmReachResult solveArmReachPosed(const Model& model, Data& data, const ArmChain& arm, const ArmReachDef& def,
                                  const Eigen::VectorXd& q, const Eigen::Vector3d& p_WTarget) {
  if (!withinArmLength(model, data, arm, def, p_WTarget)) {
    forwardKinematicsBodies(model, data, q, arm.bodies);
    ArmReachResult far;
    far.q = q;
    far.residual = (p_WTarget - framePlacement(model, data, arm.hand_frame).translation()).norm();
    return far;
  }
  ArmReachResult best = reachFrom(model, data, arm, def, q, p_WTarget);
  if (best.reached || !def.restart_mid_range) return best;
  // a local method stalls where the arm must swing through: once more from the middle of
  // every arm joint's range, and the better of the two
  Eigen::VectorXd q_mid = q;
  for (std::size_t k = 0; k < arm.joints.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    if (arm.lower[i] < arm.upper[i]) q_mid[model.nq - model.nj + arm.joints[k]] = 0.5 * (arm.lower[i] + arm.upper[i]);
  }
  ArmReachResult second = reachFrom(model, data, arm, def, q_mid, p_WTarget);
  second.iterations += best.iterations;
  if (second.reached || second.residual < best.residual) return second;
  best.iterations = second.iterations;
  forwardKinematicsBodies(model, data, best.q, arm.bodies);
  return best;
}

}  // namespace pushsim::control
