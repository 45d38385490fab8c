#include "engine/scenario/standing_pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "control/model/configuration.hpp"
#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "engine/scenario/robot_description.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "engine/scenario/urdf_input.hpp"
#include "engine/scenario/yaml_reader.hpp"

namespace pushsim::engine {
namespace {

namespace fs = std::filesystem;

std::string fixed(double x, int digits) {
  char buf[64];
  // a value that prints as zero prints as 0, not -0
  std::snprintf(buf, sizeof buf, "%.*f", digits, std::abs(x) < 0.5 * std::pow(10.0, -digits) ? 0.0 : x);
  return buf;
}

// the solve's round-off (1e-17 m of a base that is exactly centred, 1e-27 of a quaternion
// that is exactly upright) is written as 0, so the file reads as what it is: 1e-12 m or rad
// is far below anything the simulation resolves
void snapRoundOff(Eigen::VectorXd& q) {
  constexpr double kRoundOff = 1e-12;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (std::abs(q[i]) < kRoundOff) q[i] = 0.0;
  }
  q.segment<4>(3).normalize();
}

bool fileHasPosture(const std::string& path, const std::string& name) {
  if (!fs::exists(path)) return false;
  const YamlNode file = YamlNode::loadFile(path);
  return file.isMap() && file.has("postures") && file.child("postures").isMap() &&
         file.child("postures").has(name);
}

// the zero configuration (a joint whose limits exclude 0 rad at its nearer limit), its soles'
// midpoint moved to the world origin
Eigen::VectorXd zeroSeed(const control::Model& model, const int soles[2]) {
  Eigen::VectorXd q = control::neutral(model);
  for (int j = 0; j < model.nj; ++j) {
    const control::JointLimits& lim = model.bodies[static_cast<std::size_t>(j) + 1].limits;
    if (lim.lower <= lim.upper) q[7 + j] = std::clamp(0.0, lim.lower, lim.upper);
  }
  control::Data data(model);
  control::forwardKinematics(model, data, q);
  const Eigen::Vector3d mid = 0.5 * (control::framePlacement(model, data, soles[0]).translation() +
                                     control::framePlacement(model, data, soles[1]).translation());
  q.head<3>() -= mid;
  return q;
}

}  // namespace

StandingPose computeStandingPose(const StandingPoseRequest& request) {
  if (request.com_height.has_value() == request.knee_bend.has_value()) {
    throw ScenarioError("pose: give exactly one of --height (the CoM height [m]) and --knee (the knee bend [rad])");
  }
  if (request.name.empty()) throw ScenarioError("pose: --name: the posture needs a name");
  if (!fs::is_regular_file(request.urdf)) {
    throw ScenarioError(request.urdf + ": the URDF does not exist or is not a regular file");
  }
  const RobotDescription description = loadRobotDescription(request.urdf);
  StandingPose out;
  out.model = applyRobotDescription(description, loadUrdfInput(request.urdf, urdfOptions(description)));
  const control::Model& model = out.model;
  out.postures = fs::absolute(request.postures.empty() ? description.postures : request.postures)
                     .lexically_normal()
                     .string();
  const std::string left = description.feet[0].frame;
  const std::string right = description.feet[1].frame;
  const int soles[2] = {model.frameIndex(left), model.frameIndex(right)};

  Eigen::VectorXd q0;
  out.seed = request.from;
  if (out.seed.empty() && fileHasPosture(out.postures, "stand")) out.seed = "stand";
  if (out.seed.empty()) {
    out.seed = "zero";
    q0 = zeroSeed(model, soles);
  } else {
    if (!fs::exists(out.postures)) {
      throw ScenarioError(out.postures + ": --from " + out.seed + ": the postures file does not exist");
    }
    q0 = loadPosture(out.postures, out.seed, model).q;
  }
  control::Data data(model);
  control::forwardKinematics(model, data, q0);
  out.width = request.width.value_or(std::abs(control::framePlacement(model, data, soles[0]).translation().y() -
                                              control::framePlacement(model, data, soles[1]).translation().y()));
  if (!std::isfinite(out.width) || out.width <= 0.0) {
    throw ScenarioError("pose: --width: must be > 0 m (the seed '" + out.seed + "' gives " + fixed(out.width, 4) + " m)");
  }

  control::StandingPostureDef def;
  def.left_sole = left;
  def.right_sole = right;
  def.width = out.width;
  def.by_knee_bend = request.knee_bend.has_value();
  def.com_height = request.com_height.value_or(0.0);
  def.knee_bend = request.knee_bend.value_or(0.0);
  if (!def.by_knee_bend && !(def.com_height > 0.0 && std::isfinite(def.com_height))) {
    throw ScenarioError("pose: --height: must be finite and > 0 m");
  }
  try {
    out.solve = control::standingPosture(model, q0, def);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(request.urdf + ": pose: " + e.what());
  }
  const std::string target = def.by_knee_bend ? "knee bend " + fixed(def.knee_bend, 4) + " rad"
                                              : "CoM height " + fixed(def.com_height, 4) + " m";
  if (!out.solve.converged) {
    throw ScenarioError(request.urdf + ": pose: no standing posture with " + target + " and width " +
                        fixed(out.width, 4) + " m from the seed '" + out.seed + "' (residual " +
                        fixed(out.solve.residual, 9) + " after " + std::to_string(out.solve.iterations) +
                        " Gauss-Newton steps): the legs cannot reach it");
  }
  if (!out.solve.outside_limits.empty()) {
    std::string joints;
    for (const int j : out.solve.outside_limits) {
      const control::JointLimits& lim = model.bodies[static_cast<std::size_t>(j) + 1].limits;
      joints += (joints.empty() ? "" : ", ") + model.joint_names[static_cast<std::size_t>(j)] + " at " +
                fixed(out.solve.q[7 + j], 4) + " rad (limits [" + fixed(lim.lower, 4) + ", " + fixed(lim.upper, 4) + "])";
    }
    throw ScenarioError(request.urdf + ": pose: the standing posture with " + target +
                        " puts joints outside their limits: " + joints);
  }

  out.posture.name = request.name;
  out.posture.q = out.solve.q;
  snapRoundOff(out.posture.q);
  control::forwardKinematics(model, data, out.posture.q);
  const Eigen::Vector3d com = control::centerOfMass(model, data, out.posture.q);
  out.comments.push_back("written by pushsim pose (" + target + ", width " + fixed(out.width, 4) +
                         " m, seed " + out.seed + "): soles flat on z = 0, CoM over their midpoint");
  out.comments.push_back("CoM in world [m]: [" + fixed(com.x(), 6) + ", " + fixed(com.y(), 6) + ", " +
                         fixed(com.z(), 6) + "]");
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d p = control::framePlacement(model, data, soles[i]).translation();
    out.comments.push_back((i == 0 ? left : right) + " in world [m]: [" + fixed(p.x(), 6) + ", " +
                           fixed(p.y(), 6) + ", " + fixed(p.z(), 6) + "]");
  }
  return out;
}

}  // namespace pushsim::engine
