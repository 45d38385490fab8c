#include "engine/scenario/robot_description.hpp"

#include <fnmatch.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "control/model/model_edit.hpp"
#include "engine/scenario/yaml_reader.hpp"

namespace pushsim::engine {
namespace {

namespace fs = std::filesystem;

HandDescription handOf(const YamlNode& node) {
  node.expectMap({"frame", "link", "position"});
  HandDescription h;
  h.frame = node.child("frame").asString();
  if (node.has("link")) h.link = node.child("link").asString();
  if (node.has("position")) {
    if (h.link.empty()) node.child("position").fail("a contact point needs the link it is on (hands.<side>.link)");
    h.position = node.child("position").asVector3();
  }
  return h;
}

FootDescription footOf(const YamlNode& node) {
  node.expectMap({"frame", "link", "position", "sole"});
  FootDescription f;
  f.frame = node.child("frame").asString();
  if (node.has("link")) f.link = node.child("link").asString();
  if (node.has("position")) {
    if (f.link.empty()) node.child("position").fail("a position needs the link it is on (feet.<side>.link)");
    f.position = node.child("position").asVector3();
  }
  if (node.has("sole")) {
    const YamlNode sole = node.child("sole");
    const Eigen::VectorXd v = sole.asVector();
    if (v.size() != 2 || !(v.array() > 0.0).all() || !(v.array() < 1.0).all()) {
      sole.fail("expected [length, width] in (0, 1) m");
    }
    f.sole = v;
  }
  return f;
}

}  // namespace

std::vector<std::string> jointGroupOf(const JointGroups& groups, const control::Model& model) {
  std::vector<std::string> out(static_cast<std::size_t>(model.nj));
  for (std::size_t j = 0; j < out.size(); ++j) {
    for (const auto& [name, globs] : groups) {
      for (const std::string& g : globs) {
        if (out[j].empty() && fnmatch(g.c_str(), model.joint_names[j].c_str(), 0) == 0) out[j] = name;
      }
    }
  }
  return out;
}

RobotDescription loadRobotDescription(const std::string& urdf_path) {
  RobotDescription d;
  const fs::path dir = fs::path(urdf_path).parent_path();
  const fs::path file = dir / "robot.yaml";
  d.postures = (dir / "postures.yaml").string();
  std::error_code ec;
  if (!fs::exists(file, ec)) return d;
  d.path = file.string();
  const YamlNode root = YamlNode::loadFile(d.path);
  if (!root.isMap()) root.fail("a robot description is a map (package_paths, postures, feet, ...)");
  root.expectMap({"package_paths", "postures", "locked_joints", "feet", "hands", "trunk",
                  "ignore_collision_meshes", "joint_groups"});
  if (root.has("package_paths")) {
    for (const YamlNode& p : root.child("package_paths").items()) {
      const fs::path path = dir / p.asString();
      if (!fs::is_directory(path, ec)) p.fail("'" + path.string() + "' is not a folder");
      d.package_paths.push_back(fs::absolute(path, ec).lexically_normal().string());
    }
  }
  if (root.has("postures")) {
    const YamlNode p = root.child("postures");
    const fs::path path = dir / p.asString();
    if (!fs::is_regular_file(path, ec)) p.fail("the postures file '" + path.string() + "' does not exist");
    d.postures = path.lexically_normal().string();
    d.postures_given = true;
  }
  if (root.has("locked_joints")) {
    for (const YamlNode& j : root.child("locked_joints").items()) d.locked_joints.push_back(j.asString());
  }
  if (root.has("feet")) {
    const YamlNode feet = root.child("feet");
    feet.expectMap({"left", "right"});
    if (feet.has("left")) d.feet[0] = footOf(feet.child("left"));
    if (feet.has("right")) d.feet[1] = footOf(feet.child("right"));
  }
  if (root.has("hands")) {
    const YamlNode hands = root.child("hands");
    hands.expectMap({"left", "right"});
    if (hands.has("left")) d.hands[0] = handOf(hands.child("left"));
    if (hands.has("right")) d.hands[1] = handOf(hands.child("right"));
  }
  d.trunk_frame = root.getString("trunk", d.trunk_frame);
  d.ignore_collision_meshes = root.getBool("ignore_collision_meshes", false);
  if (root.has("joint_groups")) {
    for (const auto& [name, globs] : root.child("joint_groups").entries()) {
      std::vector<std::string> patterns;
      for (const YamlNode& g : globs.items()) patterns.push_back(g.asString());
      if (patterns.empty()) globs.fail("a joint group needs at least one joint pattern");
      d.joint_groups.emplace_back(name, std::move(patterns));
    }
  }
  return d;
}

control::UrdfOptions urdfOptions(const RobotDescription& description) {
  control::UrdfOptions options;
  control::PackagePaths own;
  own.origin = description.path.empty() ? "the robot description's package_paths (no robot.yaml beside the URDF)"
                                        : description.path + " package_paths";
  own.dirs = description.package_paths;
  options.packages.push_back(own);
  options.packages.push_back(control::rosPackagePath(std::getenv("ROS_PACKAGE_PATH")));
  options.locked_joints = description.locked_joints;
  return options;
}

control::Model applyRobotDescription(const RobotDescription& d, control::Model model) {
  if (d.path.empty()) return model;  // the defaults are checked where they are used, as before
  if (d.ignore_collision_meshes) model = control::withoutCollisionMeshes(model);
  const YamlNode root = YamlNode::loadFile(d.path);
  const char* sides[2] = {"left", "right"};
  for (int i = 0; i < 2; ++i) {
    const FootDescription& f = d.feet[i];
    const bool given = root.has("feet") && root.child("feet").has(sides[i]);
    if (!given) {
      if (model.findFrame(f.frame) < 0) {
        root.fail(std::string("the robot has no frame '") + f.frame + "' (the default of feet." +
                  sides[i] + "; name the robot's sole frame there)");
      }
      continue;
    }
    const YamlNode node = root.child("feet").child(sides[i]);
    if (!f.link.empty()) {
      const int link = model.findFrame(f.link);
      if (link < 0) node.child("link").fail("the robot has no link '" + f.link + "'");
      if (model.findFrame(f.frame) >= 0) {
        node.child("frame").fail("the robot has a frame '" + f.frame + "' already; leave out link and position to use it");
      }
      model = control::addFrame(model, f.frame, link, Eigen::Isometry3d(Eigen::Translation3d(f.position)));
    } else if (model.findFrame(f.frame) < 0) {
      node.child("frame").fail("the robot has no frame '" + f.frame + "' (give link and position to make one)");
    }
    if (f.sole.x() > 0.0) {
      // a thin box whose bottom face is the sole, centred on the frame
      constexpr double kThickness = 0.02;  // [m]
      Eigen::Isometry3d X_FG = Eigen::Isometry3d::Identity();
      X_FG.translation().z() = 0.5 * kThickness;
      model = control::addCollisionBox(model, model.frameIndex(f.frame), X_FG,
                                       Eigen::Vector3d(f.sole.x(), f.sole.y(), kThickness));
    }
  }
  if (model.findFrame(d.trunk_frame) < 0 && root.has("trunk")) {
    root.child("trunk").fail("the robot has no frame '" + d.trunk_frame + "'");
  }
  if (root.has("hands")) {
    const YamlNode hands = root.child("hands");
    for (int i = 0; i < 2; ++i) {
      if (!hands.has(sides[i])) continue;
      const HandDescription& h = d.hands[i];
      const YamlNode node = hands.child(sides[i]);
      if (!h.link.empty()) {
        const int link = model.findFrame(h.link);
        if (link < 0) node.child("link").fail("the robot has no link '" + h.link + "'");
        if (model.findFrame(h.frame) >= 0) {
          node.child("frame").fail("the robot has a frame '" + h.frame + "' already; leave out link and position to use it");
        }
        model = control::addFrame(model, h.frame, link, Eigen::Isometry3d(Eigen::Translation3d(h.position)));
      } else if (model.findFrame(h.frame) < 0) {
        node.child("frame").fail("the robot has no frame '" + h.frame + "' (give link and position to make one)");
      }
    }
  }
  if (root.has("joint_groups")) {
    for (const auto& [name, globs] : root.child("joint_groups").entries()) {
      for (const YamlNode& g : globs.items()) {
        bool matched = false;
        for (const std::string& joint : model.joint_names) {
          matched = matched || fnmatch(g.asString().c_str(), joint.c_str(), 0) == 0;
        }
        if (!matched) g.fail("matches no joint of the robot");
      }
    }
  }
  return model;
}

}  // namespace pushsim::engine
