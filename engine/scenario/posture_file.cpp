#include "engine/scenario/posture_file.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/scenario/yaml_reader.hpp"

namespace pushsim::engine {

Posture loadPosture(const std::string& path, const std::string& name, const control::Model& model) {
  const YamlNode file = YamlNode::loadFile(path);
  file.expectMap({"postures"});
  const YamlNode root = file.child("postures");
  if (!root.isMap()) root.fail("expected a map of named postures");
  if (!root.has(name)) {
    std::string names;
    for (const auto& [key, node] : root.entries()) names += (names.empty() ? "" : ", ") + key;
    root.fail("no posture named '" + name + "' (have: " + names + ")");
  }
  const YamlNode p = root.child(name);
  p.expectMap({"base_position", "base_orientation", "support", "joints"});
  Posture out;
  out.name = name;
  out.q = Eigen::VectorXd::Zero(model.nq);
  out.q.head<3>() = p.child("base_position").asVector3();
  const YamlNode quat = p.child("base_orientation");
  const Eigen::VectorXd wxyz = quat.asVector();
  if (wxyz.size() != 4 || std::abs(wxyz.norm() - 1.0) > 1e-6) {
    quat.fail("expected a unit quaternion [w, x, y, z]");
  }
  out.q.segment<4>(3) = Eigen::Vector4d(wxyz[1], wxyz[2], wxyz[3], wxyz[0]).normalized();
  if (p.has("support")) {
    out.left_support = out.right_support = false;
    for (const YamlNode& foot : p.child("support").items()) {
      const std::string side = foot.asString();
      if (side == "left") {
        out.left_support = true;
      } else if (side == "right") {
        out.right_support = true;
      } else {
        foot.fail("expected 'left' or 'right'");
      }
    }
    if (!out.left_support && !out.right_support) p.child("support").fail("needs at least one foot");
  }
  const YamlNode joints = p.child("joints");
  std::vector<bool> seen(model.nj, false);
  for (const auto& [joint, value] : joints.entries()) {
    const int j = model.findJoint(joint);
    if (j < 0) value.fail("the model " + model.source + " has no joint '" + joint + "'");
    const double angle = value.asDouble();
    const control::JointLimits& lim = model.bodies[j + 1].limits;
    if (angle < lim.lower || angle > lim.upper) {
      value.fail("angle " + std::to_string(angle) + " rad is outside the joint limits [" +
                 std::to_string(lim.lower) + ", " + std::to_string(lim.upper) + "]");
    }
    out.q[7 + j] = angle;
    seen[j] = true;
  }
  for (int j = 0; j < model.nj; ++j) {
    if (!seen[j]) joints.fail("missing joint '" + model.joint_names[j] + "'");
  }
  return out;
}

}  // namespace pushsim::engine
