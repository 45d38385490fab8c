#include "control/model/standing_posture.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/model/configuration.hpp"
#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/so3.hpp"

namespace pushsim::control {
namespace {

// a joint axis counts as "along world y" within about 8 degrees: pitch joints of a leg
// standing near upright, not the hip roll or yaw
constexpr double kPitchAxisCos = 0.99;
// a seed knee nearer straight than this is bent by kSeedKneeBend first [rad]
constexpr double kStraightKnee = 0.1;
constexpr double kSeedKneeBend = 0.3;
// the largest entry of one Gauss-Newton step [m or rad]: far from the solution the
// linearization is poor, and a full step can fold a leg over
constexpr double kMaxStep = 0.3;

int frameOrThrow(const Model& model, const std::string& name) {
  const int f = model.findFrame(name);
  if (f < 0) throw std::invalid_argument("standingPosture: the model has no sole frame '" + name + "'");
  return f;
}

void checkDef(const StandingPostureDef& def) {
  if (!std::isfinite(def.width) || def.width <= 0.0) {
    throw std::invalid_argument("standingPosture: the width must be finite and > 0 m");
  }
  if (def.by_knee_bend ? !std::isfinite(def.knee_bend)
                       : (!std::isfinite(def.com_height) || def.com_height <= 0.0)) {
    throw std::invalid_argument(def.by_knee_bend
                                    ? "standingPosture: the knee bend must be finite"
                                    : "standingPosture: the CoM height must be finite and > 0 m");
  }
}

// bends a straight seed knee towards the side its limits leave more room on
void bendStraightKnee(const Model& model, int knee, Eigen::VectorXd& q) {
  double& angle = q[7 + knee];
  if (std::abs(angle) >= kStraightKnee) return;
  const JointLimits& lim = model.bodies[static_cast<size_t>(knee) + 1].limits;
  const double bend = std::abs(lim.upper) >= std::abs(lim.lower) ? kSeedKneeBend : -kSeedKneeBend;
  angle = std::clamp(bend, lim.lower, lim.upper);
}

}  // namespace

int legKnee(const Model& model, const Eigen::VectorXd& q, const std::string& sole_frame) {
  if (q.size() != model.nq) throw std::invalid_argument("legKnee: q must have nq entries");
  const int f = frameOrThrow(model, sole_frame);
  Data data(model);
  forwardKinematics(model, data, q);
  std::vector<int> pitch;  // from the sole inwards
  for (const int j : model.chainJoints(f)) {
    const Body& b = model.bodies[static_cast<size_t>(j) + 1];
    const Eigen::Vector3d axis_W = data.X_WB[static_cast<size_t>(j) + 1].linear() * b.axis_B;
    if (std::abs(axis_W.y()) >= kPitchAxisCos) pitch.push_back(j);
  }
  if (pitch.size() != 3) {
    throw std::invalid_argument("the leg of '" + sole_frame + "' has " + std::to_string(pitch.size()) +
                                " joints about the world y axis, not 3 (hip, knee and ankle pitch): "
                                "no knee to bend; give the CoM height instead");
  }
  return pitch[1];
}

StandingPostureResult standingPosture(const Model& model, const Eigen::VectorXd& q0,
                                      const StandingPostureDef& def) {
  if (q0.size() != model.nq) throw std::invalid_argument("standingPosture: q0 must have nq entries");
  checkDef(def);
  const int frames[2] = {frameOrThrow(model, def.left_sole), frameOrThrow(model, def.right_sole)};
  const Eigen::Vector3d p_WS_target[2] = {Eigen::Vector3d(0.0, 0.5 * def.width, 0.0),
                                          Eigen::Vector3d(0.0, -0.5 * def.width, 0.0)};

  StandingPostureResult out;
  out.q = q0;
  // knees: required for the bend target; for the height target only to unbend the seed
  try {
    out.knees = {legKnee(model, q0, def.left_sole), legKnee(model, q0, def.right_sole)};
  } catch (const std::invalid_argument&) {
    if (def.by_knee_bend) throw;
  }
  for (const int k : out.knees) {
    if (def.by_knee_bend) {
      out.q[7 + k] = def.knee_bend;
    } else {
      bendStraightKnee(model, k, out.q);
    }
  }

  std::vector<bool> leg(static_cast<size_t>(model.nj), false);
  for (const int f : frames) {
    for (const int j : model.chainJoints(f)) leg[static_cast<size_t>(j)] = true;
  }
  std::vector<int> held;
  for (int j = 0; j < model.nj; ++j) {
    if (!leg[static_cast<size_t>(j)]) held.push_back(j);
  }
  const Eigen::Quaterniond q_WB0 = baseQuaternion(q0);
  const Eigen::VectorXd q_seed = out.q;  // q0 with its knees bent where needed

  const int rows = 12 + 3 + 3 + static_cast<int>(held.size());
  Eigen::MatrixXd J(rows, model.nv);
  Eigen::MatrixXd J_frame(6, model.nv);
  Eigen::VectorXd r(rows);
  Data data(model);
  for (out.iterations = 0;; ++out.iterations) {
    forwardKinematics(model, data, out.q);
    J.setZero();
    int k = 0;
    for (int i = 0; i < 2; ++i, k += 6) {
      const Eigen::Isometry3d X = framePlacement(model, data, frames[i]);
      frameJacobian(model, data, frames[i], ReferenceFrame::LocalWorldAligned, J_frame);
      J.middleRows(k, 6) = J_frame;
      r.segment<3>(k) = X.translation() - p_WS_target[i];
      r.segment<3>(k + 3) = logSO3(X.linear());  // level and facing +x: R_WS* = I
    }
    jacobianCenterOfMass(model, data, out.q);
    J.middleRows(k, 2) = data.J_Com.topRows(2);
    r.segment<2>(k) = data.p_WCom.head<2>();
    k += 2;
    if (def.by_knee_bend) {
      r[k] = 0.0;
      for (const int knee : out.knees) {
        J(k, 6 + knee) = 0.5;
        r[k] += 0.5 * (out.q[7 + knee] - def.knee_bend);
      }
    } else {
      J.row(k) = data.J_Com.row(2);
      r[k] = data.p_WCom.z() - def.com_height;
    }
    ++k;
    J.block(k, 3, 3, 3).setIdentity();  // the base's angular velocity is in base axes
    r.segment<3>(k) = quatLog(q_WB0.conjugate() * baseQuaternion(out.q));
    k += 3;
    for (const int j : held) {
      J(k, 6 + j) = 1.0;
      r[k] = out.q[7 + j] - q0[7 + j];
      ++k;
    }
    out.residual = r.norm();
    out.converged = out.residual <= def.tolerance;
    if (!std::isfinite(out.residual)) break;
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
    // towards the seed inside the null space of the targets, (I - J+ J) (q_seed [-] q): a
    // leg with more than six joints (our humanoid's hip and ankle rotation) ends where the
    // seed had its redundant joints, not wherever the first steps left them
    Eigen::VectorXd e = difference(model, out.q, q_seed);
    e.head<6>().setZero();  // the joints' angles only: the seed's base pose is arbitrary
    const Eigen::VectorXd toward_seed = e - cod.solve(J * e);
    if ((out.converged && toward_seed.norm() <= def.tolerance) || out.iterations >= def.max_iterations) break;
    Eigen::VectorXd dv = cod.solve(-r) + toward_seed;
    const double largest = dv.cwiseAbs().maxCoeff();
    if (largest > kMaxStep) dv *= kMaxStep / largest;
    integrate(model, out.q, dv, 1.0, out.q);
  }
  // the held joints are the seed's exactly, not to the solve's round-off (a seed at a limit,
  // such as an elbow at its 0 rad stop, would else end 1e-17 rad outside it)
  for (const int j : held) out.q[7 + j] = q0[7 + j];
  for (int j = 0; j < model.nj; ++j) {
    const JointLimits& lim = model.bodies[static_cast<size_t>(j) + 1].limits;
    if (out.q[7 + j] < lim.lower || out.q[7 + j] > lim.upper) out.outside_limits.push_back(j);
  }
  return out;
}

}  // namespace pushsim::control
