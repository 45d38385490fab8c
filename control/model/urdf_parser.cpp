#include "control/model/urdf_parser.hpp"

#include <console_bridge/console.h>
#include <fnmatch.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "control/model/spatial_inertia_ops.hpp"

namespace pushsim::control {
namespace {

// where each element stands in the file: urdfdom forgets both lines and joint order
struct XmlIndex {
  std::map<std::string, int> joint_rank;  // file order of <joint> elements
  std::map<std::string, int> link_line;
  std::map<std::string, int> joint_line;
};

std::string where(const std::string& source, const std::map<std::string, int>& lines,
                  const std::string& name) {
  auto it = lines.find(name);
  return it == lines.end() ? source : source + ":" + std::to_string(it->second);
}

// the whole text is one finite number (leading and trailing blanks allowed)
bool finiteNumber(const char* text) {
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if (end == text) return false;
  while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r') ++end;
  return *end == '\0' && std::isfinite(x);
}

// urdfdom 3.0.1 loads an unreadable <inertia> number (ixx="1e400", "abc") as 0 and drops a
// whole <inertial> whose <mass> it cannot read, without a word: a link then weighs nothing
// or spins freely. Checked here, where the line is known.
void requireReadableInertial(const TiXmlElement& link, const std::string& source) {
  const TiXmlElement* inertial = link.FirstChildElement("inertial");
  if (inertial == nullptr) return;
  const auto check = [&](const TiXmlElement* e, std::initializer_list<const char*> keys) {
    if (e == nullptr) return;
    for (const char* key : keys) {
      const char* text = e->Attribute(key);
      if (text == nullptr || finiteNumber(text)) continue;
      throw UrdfError(source + ":" + std::to_string(e->Row()) + ": link '" + link.Attribute("name") + "': <" +
                      e->ValueStr() + " " + key + "=\"" + text + "\">: not a finite number");
    }
  };
  check(inertial->FirstChildElement("mass"), {"value"});
  check(inertial->FirstChildElement("inertia"), {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"});
}

XmlIndex indexXml(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    // tinyxml reports row 0 when the text ends inside an element
    const std::string at = doc.ErrorRow() > 0 ? ":" + std::to_string(doc.ErrorRow()) + ":" +
                                                    std::to_string(doc.ErrorCol())
                                              : "";
    throw UrdfError(source + at + ": malformed XML: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw UrdfError(source + ": no <robot> element");
  XmlIndex index;
  int rank = 0;
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;
    if (e->ValueStr() == "joint") {
      index.joint_rank[name] = rank++;
      index.joint_line[name] = e->Row();
    } else if (e->ValueStr() == "link") {
      index.link_line[name] = e->Row();
      requireReadableInertial(*e, source);
    }
  }
  return index;
}

// urdfdom reports through console_bridge's process-wide handler; collect its errors
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const std::string& source) {
  static std::mutex handler_mutex;
  std::lock_guard<std::mutex> lock(handler_mutex);
  CollectingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::useOutputHandler(previous);
  if (!model) {
    std::string msg = source + ": invalid URDF";
    for (const std::string& m : handler.messages) msg += "\n  " + m;
    throw UrdfError(msg);
  }
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z).normalized().toRotationMatrix();
  return X;
}

bool finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

class TreeBuilder {
 public:
  TreeBuilder(const urdf::ModelInterface& urdf, const XmlIndex& index, std::string source,
              std::string mesh_dir, const UrdfOptions& options)
      : urdf_(urdf),
        index_(index),
        source_(std::move(source)),
        mesh_dir_(std::move(mesh_dir)),
        options_(options) {}

  Model build() {
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw UrdfError(source_ + ": no root link");
    model_.name = urdf_.getName();
    model_.source = source_;
    Body base;
    base.name = root->name;
    model_.bodies.push_back(base);
    for (const std::string& pattern : options_.locked_joints) {
      bool matched = false;
      for (const auto& [name, joint] : urdf_.joints_) {
        if (fnmatch(pattern.c_str(), name.c_str(), 0) != 0) continue;
        if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
          locked_.insert(name);
          matched = true;
        }
      }
      if (!matched) {
        throw UrdfError(source_ + ": cannot lock '" + pattern +
                        "': it matches no revolute or continuous joint of the URDF");
      }
    }
    visit(*root, 0, Eigen::Isometry3d::Identity());
    finish();
    return std::move(model_);
  }

 private:
  [[noreturn]] void linkError(const std::string& link, const std::string& msg) const {
    throw UrdfError(where(source_, index_.link_line, link) + ": <link name=\"" + link +
                    "\">: " + msg);
  }
  [[noreturn]] void jointError(const std::string& joint, const std::string& msg) const {
    throw UrdfError(where(source_, index_.joint_line, joint) + ": <joint name=\"" + joint +
                    "\">: " + msg);
  }

  // `link` is rigidly attached to body `body` at pose X_BL
  void visit(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
    model_.frames.push_back(Frame{link.name, body, X_BL});
    if (link.inertial) mergeInertial(link, body, X_BL);
    for (const auto& visual : link.visual_array) {
      if (visual && visual->geometry) {
        model_.visuals.push_back(makeGeometry(link.name, body, X_BL * toIsometry(visual->origin),
                                              *visual->geometry, visual->material.get()));
      }
    }
    for (const auto& collision : link.collision_array) {
      if (collision && collision->geometry) {
        model_.collisions.push_back(makeGeometry(
            link.name, body, X_BL * toIsometry(collision->origin), *collision->geometry, nullptr));
      }
    }
    for (const urdf::JointSharedPtr& joint : childJointsInFileOrder(link)) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      const Eigen::Isometry3d X_LJ = toIsometry(joint->parent_to_joint_origin_transform);
      if (!finite(X_LJ)) jointError(joint->name, "non-finite <origin>");
      const bool locked = locked_.count(joint->name) > 0;
      switch (locked ? urdf::Joint::FIXED : joint->type) {
        case urdf::Joint::FIXED:
          visit(*child, body, X_BL * X_LJ);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          visit(*child, addRevoluteBody(*joint, *child, body, X_BL * X_LJ),
                Eigen::Isometry3d::Identity());
          break;
        default:
          jointError(joint->name,
                     "unsupported joint type (pushsim accepts revolute, continuous and fixed)");
      }
    }
  }

  std::vector<urdf::JointSharedPtr> childJointsInFileOrder(const urdf::Link& link) const {
    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::sort(joints.begin(), joints.end(), [&](const auto& a, const auto& b) {
      return index_.joint_rank.at(a->name) < index_.joint_rank.at(b->name);
    });
    return joints;
  }

  int addRevoluteBody(const urdf::Joint& joint, const urdf::Link& child, int parent,
                      const Eigen::Isometry3d& X_PB) {
    Body body;
    body.name = child.name;
    body.joint_name = joint.name;
    body.parent = parent;
    body.X_PB = X_PB;
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9) jointError(joint.name, "zero or non-finite <axis>");
    body.axis_B = axis.normalized();
    if (!joint.limits) jointError(joint.name, "actuated joint needs a <limit> with an effort");
    body.limits.effort = joint.limits->effort;
    body.limits.velocity = joint.limits->velocity;
    if (!(body.limits.effort > 0.0) || !std::isfinite(body.limits.effort)) {
      jointError(joint.name, "<limit effort> must be a positive torque [N m]");
    }
    if (joint.type == urdf::Joint::CONTINUOUS) {
      body.limits.lower = -INFINITY;
      body.limits.upper = INFINITY;
    } else {
      body.limits.lower = joint.limits->lower;
      body.limits.upper = joint.limits->upper;
      if (!std::isfinite(body.limits.lower) || !std::isfinite(body.limits.upper) ||
          body.limits.lower > body.limits.upper) {
        jointError(joint.name, "<limit lower upper> must be finite with lower <= upper");
      }
    }
    model_.bodies.push_back(body);
    model_.joint_names.push_back(joint.name);
    return static_cast<int>(model_.bodies.size()) - 1;
  }

  void mergeInertial(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
    const urdf::Inertial& in = *link.inertial;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!std::isfinite(in.mass) || in.mass < 0.0) linkError(link.name, "<mass> must be >= 0 [kg]");
    if (!I.allFinite()) linkError(link.name, "non-finite <inertia>");
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const double tol = 1e-12 + 1e-9 * moments.cwiseAbs().maxCoeff();
    if (moments.minCoeff() < -tol ||
        moments[0] + moments[1] < moments[2] - tol) {
      linkError(link.name,
                "<inertia> is not physical (needs positive principal moments obeying the "
                "triangle inequality)");
    }
    const Eigen::Isometry3d X_BI = X_BL * toIsometry(in.origin);
    SpatialInertia link_inertia;
    link_inertia.mass = in.mass;
    link_inertia.p_BCom = X_BI.translation();
    link_inertia.I_Com = X_BI.linear() * I * X_BI.linear().transpose();
    model_.bodies[body].inertia = combine(model_.bodies[body].inertia, link_inertia);
  }

  Geometry makeGeometry(const std::string& link, int body, const Eigen::Isometry3d& X_BG,
                        const urdf::Geometry& g, const urdf::Material* material) const {
    Geometry out;
    out.link = link;
    out.body = body;
    out.X_BG = X_BG;
    if (material != nullptr) {
      out.rgba = Eigen::Vector4d(material->color.r, material->color.g, material->color.b,
                                 material->color.a);
    }
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(g);
        out.shape.type = Shape::Type::Box;
        out.shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE:
        out.shape.type = Shape::Type::Sphere;
        out.shape.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(g).radius, 0, 0);
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cyl = static_cast<const urdf::Cylinder&>(g);
        out.shape.type = Shape::Type::Cylinder;
        out.shape.size = Eigen::Vector3d(cyl.radius, cyl.length, 0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        out.shape.type = Shape::Type::Mesh;
        out.shape.mesh_path = resolveMesh(link, mesh.filename);
        out.shape.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        break;
      }
    }
    if (!out.shape.size.allFinite() || (out.shape.size.array() < 0).any()) {
      linkError(link, "geometry sizes must be finite and >= 0 [m]");
    }
    return out;
  }

  std::string resolveMesh(const std::string& link, const std::string& filename) const {
    std::string name = filename;
    if (name.rfind("package://", 0) == 0) {
      std::optional<std::string> path;
      try {
        path = resolvePackageUri(options_.packages, name);
      } catch (const std::invalid_argument& e) {
        linkError(link, "mesh '" + filename + "': " + e.what());
      }
      if (!path) {
        const std::string package = name.substr(10, name.find('/', 10) - 10);
        linkError(link, "mesh '" + filename + "': package '" + package + "' is not in " +
                            describePackagePaths(options_.packages) +
                            "; add its folder (or the folder holding it) to the robot "
                            "description's package_paths or to ROS_PACKAGE_PATH");
      }
      name = *path;
    }
    if (name.rfind("file://", 0) == 0) name = name.substr(7);
    std::filesystem::path path(name);
    if (path.is_relative()) path = std::filesystem::path(mesh_dir_) / path;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      linkError(link, "mesh file '" + path.string() + "' does not exist");
    }
    return path.lexically_normal().string();
  }

  void finish() {
    const int nb = static_cast<int>(model_.bodies.size());
    model_.nj = nb - 1;
    model_.nq = 7 + model_.nj;
    model_.nv = 6 + model_.nj;
    model_.total_mass = 0.0;
    for (int b = 0; b < nb; ++b) {
      Body& body = model_.bodies[b];
      body.idx_q = b == 0 ? 0 : 7 + (b - 1);
      body.idx_v = b == 0 ? 0 : 6 + (b - 1);
      if (!(body.inertia.mass > 0.0)) {
        linkError(body.name, b == 0 ? "the floating base (with its fixed links) has no mass"
                                    : "moved by joint '" + body.joint_name +
                                          "' but has no mass, so the mass matrix is singular");
      }
      model_.total_mass += body.inertia.mass;
    }
  }

  const urdf::ModelInterface& urdf_;
  const XmlIndex& index_;
  std::string source_;
  std::string mesh_dir_;
  const UrdfOptions& options_;
  std::set<std::string> locked_;  // joint names the patterns of options_.locked_joints match
  Model model_;
};

}  // namespace

Model parseUrdfString(std::string_view xml_view, const std::string& source,
                      const std::string& mesh_dir, const UrdfOptions& options) {
  const std::string xml(xml_view);
  const XmlIndex index = indexXml(xml, source);
  const urdf::ModelInterfaceSharedPtr urdf = parseWithUrdfdom(xml, source);
  return TreeBuilder(*urdf, index, source, mesh_dir, options).build();
}

Model parseUrdfFile(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UrdfError(path + ": cannot read URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parseUrdfString(text.str(), path, dir.empty() ? "." : dir, options);
}

}  // namespace pushsim::control
