#include "engine/scenario/scenario_writer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "control/actuator/actuation_params.hpp"
#include "control/controller/controller_registry.hpp"
#include "control/model/model_edit.hpp"
#include "control/model/urdf_parser.hpp"
#include "engine/log/atomic_file.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/scenario/posture_file.hpp"
#include "engine/scenario/push_csv.hpp"
#include "engine/scenario/robot_description.hpp"
#include "engine/scenario/yaml_reader.hpp"

namespace pushsim::engine {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void unwritable(const std::string& field, const std::string& why) {
  throw std::invalid_argument("scenario writer: " + field + ": " + why);
}

std::string number(double x, const std::string& field) {
  if (!std::isfinite(x)) unwritable(field, "non-finite number");
  std::string out;
  appendNumber(out, x);
  return out;
}

// a YAML double-quoted string
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[(c >> 4) & 0xf];
      out += hex[c & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string vector3(const Eigen::Vector3d& v, const std::string& field) {
  return "[" + number(v.x(), field) + ", " + number(v.y(), field) + ", " + number(v.z(), field) +
         "]";
}

// The loader normalises directions and normals again. Normalising a unit vector can move it
// by an ulp, so write a vector that normalises to exactly `unit`: itself if it is a fixed
// point (as the GUI's pushes are), else a neighbour a few ulps away, or of a scaled copy.
// Almost every vector has one (all but about 1 in 2000 random ones).
Eigen::Vector3d normalizationPreimage(const Eigen::Vector3d& unit, const std::string& field) {
  if (unit.normalized() == unit) return unit;
  auto nudge = [](double v, int ulps) {
    for (; ulps > 0; --ulps) v = std::nextafter(v, HUGE_VAL);
    for (; ulps < 0; ++ulps) v = std::nextafter(v, -HUGE_VAL);
    return v;
  };
  auto search = [&](const Eigen::Vector3d& y, int ulps, Eigen::Vector3d& x) {
    for (int a = -ulps; a <= ulps; ++a) {
      for (int b = -ulps; b <= ulps; ++b) {
        for (int c = -ulps; c <= ulps; ++c) {
          x = Eigen::Vector3d(nudge(y.x(), a), nudge(y.y(), b), nudge(y.z(), c));
          if (x.normalized() == unit) return true;
        }
      }
    }
    return false;
  };
  Eigen::Vector3d x;
  if (search(unit, 3, x)) return x;
  for (int k = 1; k < 256; ++k) {
    if (search(unit * (1.0 + k / 64.0), 1, x)) return x;
  }
  unwritable(field, "no vector normalises exactly to " + vector3(unit, field) +
                        "; use a direction with u.normalized() == u");
}

std::string relativePath(const std::string& target, const fs::path& yaml_dir) {
  const fs::path abs = fs::absolute(target).lexically_normal();
  const fs::path rel = abs.lexically_relative(fs::absolute(yaml_dir).lexically_normal());
  return rel.empty() ? abs.string() : rel.string();
}

bool isGlobSafe(const std::string& name) {
  return name.find_first_of("*?[]\\") == std::string::npos;
}

// A value of a spec. Per-joint vectors become a map: "*" to the commonest value, then the
// joints that differ, so that the file stays readable; `only` (if not null) limits the map
// to those joints, for events that change some joints.
std::string paramValue(const control::ParamSpec& spec, const Eigen::VectorXd& v,
                       const control::Model& model, const std::vector<bool>* only,
                       const std::string& field) {
  for (Eigen::Index i = 0; i < v.size(); ++i) number(v[i], field);
  if (!spec.choices.empty()) {
    const double x = v.size() == 1 ? v[0] : -1.0;
    const auto index = static_cast<std::size_t>(x);
    if (x < 0.0 || x != static_cast<double>(index) || index >= spec.choices.size()) {
      unwritable(field, "not one of the choices");
    }
    return quoted(spec.choices[index]);
  }
  if (v.size() == 1 && spec.shape != control::ParamSpec::Shape::Vector) return number(v[0], field);
  const bool uniform = (v.array() == v[0]).all();
  if (uniform && only == nullptr) return number(v[0], field);
  bool names_ok = spec.shape == control::ParamSpec::Shape::PerJoint && v.size() == model.nj;
  for (int j = 0; names_ok && j < model.nj; ++j) names_ok = isGlobSafe(model.joint_names[j]);
  if (!names_ok) {
    std::string out = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number(v[i], field);
    return out + "]";
  }
  std::string out = "{";
  auto entry = [&](const std::string& key, double x) {
    out += (out.size() > 1 ? ", " : "") + quoted(key) + ": " + number(x, field);
  };
  if (only == nullptr) {
    std::map<double, int> counts;
    for (Eigen::Index i = 0; i < v.size(); ++i) ++counts[v[i]];
    double common = v[0];
    for (const auto& [x, n] : counts) {
      if (n > counts[common]) common = x;
    }
    entry("*", common);
    for (int j = 0; j < model.nj; ++j) {
      if (v[j] != common) entry(model.joint_names[j], v[j]);
    }
  } else {
    for (int j = 0; j < model.nj; ++j) {
      if ((*only)[j]) entry(model.joint_names[j], v[j]);
    }
  }
  return out + "}";
}

// every key of `values`, or with `before` only those that differ from it
std::string paramMap(const std::vector<control::ParamSpec>& specs, const control::ParamValues& values,
                     const control::ParamValues* before, const control::Model& model,
                     const std::string& field, const std::string& indent) {
  std::string out;
  for (const control::ParamSpec& spec : specs) {
    const auto it = values.find(spec.key);
    if (it == values.end()) unwritable(field + "." + spec.key, "missing");
    const Eigen::VectorXd& v = it->second;
    if (before == nullptr) {
      out += indent + spec.key + ": " + paramValue(spec, v, model, nullptr, field + "." + spec.key) +
             "\n";
      continue;
    }
    const Eigen::VectorXd& b = before->at(spec.key);
    if (b.size() == v.size() && (b.array() == v.array()).all()) continue;
    std::vector<bool> changed(static_cast<std::size_t>(v.size()), true);
    const bool per_joint = spec.shape == control::ParamSpec::Shape::PerJoint && b.size() == v.size();
    if (per_joint) {
      for (Eigen::Index i = 0; i < v.size(); ++i) changed[i] = b[i] != v[i];
    }
    out += indent + spec.key + ": " +
           paramValue(spec, v, model, per_joint ? &changed : nullptr, field + "." + spec.key) + "\n";
  }
  return out;
}

// what the Scenario keeps only in merged form, read back from the file it came from
struct RobotSource {
  std::string postures;  // resolved path
  struct Payload {
    std::string link;
    double mass = 0.0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
  };
  std::vector<Payload> payloads;
};

RobotSource robotSource(const Scenario& s) {
  RobotSource src;
  src.postures = (fs::path(s.urdf_path).parent_path() / "postures.yaml").string();
  std::error_code ec;
  if (s.path.empty() || !fs::is_regular_file(s.path, ec)) return src;
  const YamlNode root = YamlNode::loadFile(s.path);
  if (!root.isMap() || !root.has("robot")) return src;
  const YamlNode robot = root.child("robot");
  if (robot.has("postures")) {
    const fs::path p(robot.child("postures").asString());
    src.postures =
        (p.is_absolute() ? p : fs::path(s.path).parent_path() / p).lexically_normal().string();
  }
  if (robot.has("payloads")) {
    for (const YamlNode& p : robot.child("payloads").items()) {
      src.payloads.push_back({p.child("link").asString(), p.child("mass").asDouble(),
                              p.getVector3("position", Eigen::Vector3d::Zero())});
    }
  }
  return src;
}

// the URDF plus the payloads must give the scenario's model exactly
void checkModel(const Scenario& s, const RobotSource& src) {
  const RobotDescription description = loadRobotDescription(s.urdf_path);
  control::Model model =
      applyRobotDescription(description, control::parseUrdfFile(s.urdf_path, urdfOptions(description)));
  for (const RobotSource::Payload& p : src.payloads) {
    model = control::addPointMass(model, model.frameIndex(p.link), p.mass, p.p);
  }
  const control::Model& m = *s.model;
  bool same = model.bodies.size() == m.bodies.size() && model.nj == m.nj;
  for (std::size_t i = 0; same && i < m.bodies.size(); ++i) {
    const control::SpatialInertia& a = model.bodies[i].inertia;
    const control::SpatialInertia& b = m.bodies[i].inertia;
    same = a.mass == b.mass && a.p_BCom == b.p_BCom && a.I_Com == b.I_Com;
  }
  if (!same) {
    unwritable("robot", "the model differs from " + s.urdf_path + " with the payloads of " +
                            (s.path.empty() ? std::string("no source file") : s.path));
  }
}

std::string robotSection(const Scenario& s, const fs::path& dir) {
  const RobotSource src = robotSource(s);
  checkModel(s, src);
  const control::Model& model = *s.model;
  const Posture posture = loadPosture(src.postures, s.posture_name, model);
  if (posture.left_support != s.left_support || posture.right_support != s.right_support) {
    unwritable("robot.posture", "the supporting feet differ from posture '" + s.posture_name + "'");
  }
  if (s.q0.segment<4>(3) != posture.q.segment<4>(3)) {
    unwritable("robot.posture", "the base orientation differs from posture '" + s.posture_name +
                                    "' (only the position and the joints can be overridden)");
  }
  std::string out = "robot:\n";
  out += "  urdf: " + quoted(relativePath(s.urdf_path, dir)) + "\n";
  out += "  postures: " + quoted(relativePath(src.postures, dir)) + "\n";
  out += "  posture: " + quoted(s.posture_name) + "\n";
  std::string joints;
  for (int j = 0; j < model.nj; ++j) {
    if (s.q0[7 + j] == posture.q[7 + j]) continue;
    joints += (joints.empty() ? "" : ", ") + quoted(model.joint_names[j]) + ": " +
              number(s.q0[7 + j], "robot.joints");
  }
  if (!joints.empty()) out += "  joints: {" + joints + "}\n";
  if (s.q0.head<3>() != posture.q.head<3>()) {
    out += "  base_position: " + vector3(s.q0.head<3>(), "robot.base_position") + "\n";
  }
  if (!src.payloads.empty()) {
    out += "  payloads:\n";
    for (const RobotSource::Payload& p : src.payloads) {
      out += "    - {link: " + quoted(p.link) + ", mass: " + number(p.mass, "robot.payloads") +
             ", position: " + vector3(p.p, "robot.payloads") + "}\n";
    }
  }
  return out;
}

std::string worldSection(const Scenario& s) {
  const WorldDef& w = s.world;
  const WorldDef defaults;
  if (w.left_sole_frame != defaults.left_sole_frame ||
      w.right_sole_frame != defaults.right_sole_frame) {
    unwritable("world", "sole frames other than l_sole and r_sole have no YAML key");
  }
  std::string out = "world:\n";
  out += "  dt: " + number(w.dt, "world.dt") + "\n";
  out += "  substeps: " + std::to_string(w.substeps) + "\n";
  out += "  solver_iterations: " + std::to_string(w.solver_iterations) + "\n";
  out += "  gravity: " + vector3(w.gravity_W, "world.gravity") + "\n";
  out += "  collision_margin: " + number(w.collision_margin, "world.collision_margin") + "\n";
  out += "  ground: {friction: " + number(w.ground.friction, "world.ground.friction") +
         ", restitution: " + number(w.ground.restitution, "world.ground.restitution") + "}\n";
  out += "  wall:\n";
  out += std::string("    enabled: ") + (w.wall.enabled ? "true" : "false") + "\n";
  out += "    position: " + vector3(w.wall.p_WCenter, "world.wall.position") + "\n";
  out += "    yaw: " + number(w.wall.yaw, "world.wall.yaw") + "\n";
  out += "    size: " + vector3(w.wall.size, "world.wall.size") + "\n";
  out += "    friction: " + number(w.wall.friction, "world.wall.friction") + "\n";
  if (!w.contact_points.empty()) {
    out += "  contact_points:\n";
    if (w.contact_reach_lookahead != 0.0) {
      out += "    lookahead: " + number(w.contact_reach_lookahead, "world.contact_points.lookahead") + "\n";
    }
    out += "    points:\n";
    for (const ContactPointDef& c : w.contact_points) {
      const std::string field = "world.contact_points";
      out += "      - {position: " + vector3(c.p_W, field) + ", normal: " +
             vector3(normalizationPreimage(c.normal_W, field + ".normal"), field) +
             ", friction: " + number(c.friction, field) + "}\n";
    }
  }
  return out;
}

std::string csvText(const RecordedProfile& r, const std::string& field) {
  const bool points = !r.p_L.empty();
  std::string out = points ? "t,fx,fy,fz,px,py,pz\n" : "t,fx,fy,fz\n";
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    out += number(r.t[i], field);
    for (int k = 0; k < 3; ++k) out += "," + number(r.f_W[i][k], field);
    if (points) {
      for (int k = 0; k < 3; ++k) out += "," + number(r.p_L[i][k], field);
    }
    out += "\n";
  }
  return out;
}

bool sameProfile(const RecordedProfile& a, const RecordedProfile& b) {
  return a.t == b.t && a.f_W == b.f_W && a.p_L == b.p_L;
}

// a recorded profile refers to its source CSV if that still holds it, else to a new CSV
std::string recordedFile(const PushDef& p, std::size_t index, const fs::path& dir,
                         const std::string& csv_stem, std::vector<WrittenFile>& extra) {
  std::error_code ec;
  if (!p.recorded.source.empty() && fs::is_regular_file(p.recorded.source, ec)) {
    if (sameProfile(loadPushCsv(p.recorded.source), p.recorded)) {
      return relativePath(p.recorded.source, dir);
    }
  }
  std::string name = csv_stem + ".push" + std::to_string(index) + ".csv";
  extra.push_back({dir / name, csvText(p.recorded, "pushes[" + std::to_string(index) + "]")});
  return name;
}

std::string pushesSection(const Scenario& s, const fs::path& dir, const std::string& csv_stem,
                          std::vector<WrittenFile>& extra) {
  if (s.pushes.empty()) return "";
  std::string out = "pushes:\n";
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const PushDef& p = s.pushes[i];
    const std::string field = "pushes[" + std::to_string(i) + "]";
    out += "  - name: " + quoted(p.name) + "\n";
    out += "    link: " + quoted(p.link) + "\n";
    out += "    point: " + vector3(p.p_L, field + ".point") + "\n";
    out += "    start: " + number(p.start, field + ".start") + "\n";
    switch (p.profile) {
      case PushProfileType::Constant:
      case PushProfileType::HalfSine:
        out += std::string("    profile: ") +
               (p.profile == PushProfileType::Constant ? "constant" : "half_sine") + "\n";
        out += "    direction: " +
               vector3(normalizationPreimage(p.direction_W, field + ".direction"), field) + "\n";
        out += "    force: " + number(p.force, field + ".force") + "\n";
        out += "    duration: " + number(p.duration, field + ".duration") + "\n";
        break;
      case PushProfileType::Recorded:
        out += "    profile: recorded\n";
        out += "    file: " + quoted(recordedFile(p, i, dir, csv_stem, extra)) + "\n";
        out += "    scale: " + number(p.scale, field + ".scale") + "\n";
        break;
    }
  }
  return out;
}

// the faults with every key their type takes, the start as the time it resolved to (a phase
// trigger is a time once loaded, as for the pushes)
std::string faultsSection(const Scenario& s) {
  if (s.faults.empty()) return "";
  std::string out = "faults:\n";
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const FaultDef& f = s.faults[i];
    const std::string field = "faults[" + std::to_string(i) + "]";
    out += "  - name: " + quoted(f.name) + "\n";
    out += std::string("    type: ") + toString(f.type) + "\n";
    out += "    start: " + number(f.start, field + ".start") + "\n";
    if (std::isfinite(f.duration)) out += "    duration: " + number(f.duration, field + ".duration") + "\n";
    switch (f.type) {
      case FaultType::TorqueLoss:
      case FaultType::SensorStuck: out += "    joint: " + quoted(f.joint) + "\n"; break;
      case FaultType::TorqueLimit:
        out += "    joint: " + quoted(f.joint) + "\n    limit: " + number(f.limit, field + ".limit") + "\n";
        break;
      case FaultType::SensorBias:
        out += "    joint: " + quoted(f.joint) + "\n    bias: " + number(f.bias, field + ".bias") + "\n";
        break;
      case FaultType::SensorNoise:
        out += "    joint: " + quoted(f.joint) + "\n    std_q: " + number(f.std_q, field + ".std_q") +
               "\n    std_v: " + number(f.std_v, field + ".std_v") + "\n    seed: " + std::to_string(f.seed) + "\n";
        break;
      case FaultType::FootSensorZero: out += "    foot: " + f.foot + "\n"; break;
      case FaultType::Friction:
        out += "    foot: " + f.foot + "\n    friction: " + number(f.friction, field + ".friction") + "\n";
        break;
      case FaultType::Payload:
        out += "    link: " + quoted(f.link) + "\n    mass: " + number(f.mass, field + ".mass") + "\n";
        break;
    }
  }
  return out;
}

// a gait as it was given, so that the reloaded plan is the same to the bit: the keys of the
// gait section, each line indented by `in`; `field` names it in errors ("gait", "events[2].gait")
std::string gaitKeys(const control::GaitDef& g, const std::string& in, const std::string& field) {
  auto num = [&field](double x, const char* key) { return number(x, field + "." + key); };
  std::string out;
  out += in + "pattern: " + control::toString(g.pattern) + "\n";
  const bool list = g.pattern == control::GaitPattern::List;
  const bool turning = g.pattern == control::GaitPattern::TurnLeft || g.pattern == control::GaitPattern::TurnRight;
  const bool in_place = g.pattern == control::GaitPattern::InPlace;
  if (list) {
    out += in + "steps:\n";
    for (const control::GaitListStep& st : g.list) {
      out += in + "  - {side: " + control::toString(st.side) + ", x: " + num(st.target_Start.p_W.x(), "steps.x") +
             ", y: " + num(st.target_Start.p_W.y(), "steps.y") + ", yaw: " + num(st.target_Start.yaw, "steps.yaw");
      if (st.single_support) out += ", single_support: " + num(*st.single_support, "steps.single_support");
      if (st.double_support) out += ", double_support: " + num(*st.double_support, "steps.double_support");
      out += "}\n";
    }
  } else if (g.distance) {
    out += in + "distance: " + num(*g.distance, "distance") + "\n";
  } else {
    out += in + "steps: " + std::to_string(g.steps) + "\n";
  }
  if (!list && !in_place && !turning) out += in + "step_length: " + num(g.step_length, "step_length") + "\n";
  if (!list && !in_place && g.step_width) out += in + "step_width: " + num(*g.step_width, "step_width") + "\n";
  if (turning) {
    out += in + "turn: " + num(g.turn, "turn") + "\n";
    out += in + "turn_radius: " + num(g.turn_radius, "turn_radius") + "\n";
  }
  if (!list) out += in + "first_foot: " + control::toString(g.first_foot) + "\n";
  out += in + "single_support: " + num(g.single_support, "single_support") + "\n";
  out += in + "double_support: " + num(g.double_support, "double_support") + "\n";
  out += in + "start: " + num(g.start, "start") + "\n";
  out += in + "initial_double_support: " + num(g.initial_double_support, "initial_double_support") + "\n";
  out += in + "final_double_support: " + num(g.final_double_support, "final_double_support") + "\n";
  out += in + "wall_clearance: " + num(g.wall_clearance, "wall_clearance") + "\n";
  if (!g.lift) out += in + "lift: false\n";
  const control::StepReachDef& r = g.reach;
  out += in + "reach: {forward: " + num(r.forward, "reach.forward") + ", backward: " + num(r.backward, "reach.backward") +
         ", width_min: " + num(r.width_min, "reach.width_min") + ", width_max: " + num(r.width_max, "reach.width_max") +
         ", yaw_max: " + num(r.yaw_max, "reach.yaw_max") + "}\n";
  return out;
}

std::string gaitSection(const Scenario& s) {
  if (!s.gait) return "";
  return "gait:\n" + gaitKeys(*s.gait, "  ", "gait");
}

std::string motionsSection(const Scenario& s) {
  if (s.motions.empty()) return "";
  std::string out = "motions:\n";
  for (const control::JointMotion& m : s.motions) {
    out += "  - {joint: " + quoted(s.model->joint_names.at(m.joint)) +
           ", amplitude: " + number(m.amplitude, "motions.amplitude") +
           ", frequency: " + number(m.frequency, "motions.frequency") +
           ", start: " + number(m.start, "motions.start") + "}\n";
  }
  return out;
}

std::vector<control::ParamSpec> controllerSpecs(const Scenario& s) {
  const control::ControllerType* type = control::findControllerType(s.controller.type);
  if (type == nullptr) unwritable("controller.type", "unknown controller '" + s.controller.type + "'");
  return type->params();
}

std::string controllerSection(const Scenario& s) {
  std::string out = "controller:\n  type: " + quoted(s.controller.type) + "\n";
  return out + paramMap(controllerSpecs(s), s.controller.params, nullptr, *s.model, "controller",
                        "  ");
}

std::vector<control::ParamSpec> actuationSpecs(const control::ParamValues& values) {
  return control::actuationParamSpecs(control::loopChoice(values), control::sensingChoice(values));
}

// the loop and sensing choices first, as the loader reads them first
std::vector<control::ParamSpec> choicesFirst(std::vector<control::ParamSpec> specs) {
  std::stable_partition(specs.begin(), specs.end(), [](const control::ParamSpec& p) {
    return p.key == "loop" || p.key == "sensing";
  });
  return specs;
}

// every event lists what changed against the values in force before it
std::string eventsSection(const Scenario& s) {
  if (s.events.empty()) return "";
  const std::vector<control::ParamSpec> specs = controllerSpecs(s);
  std::string out = "events:\n";
  const control::ParamValues* controller = &s.controller.params;
  const control::ParamValues* actuation = &s.actuation.params;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const ControllerEvent& e = s.events[i];
    const std::string field = "events[" + std::to_string(i) + "]";
    if (e.params.empty() && e.actuation.empty() && !e.gait && !e.stop_walking) {
      unwritable(field, "changes nothing");
    }
    out += "  - t: " + number(e.t, field + ".t") + "\n";
    if (!e.params.empty()) {
      const std::string changes = paramMap(specs, e.params, controller, *s.model, field, "      ");
      out += changes.empty() ? "    controller: {}\n" : "    controller:\n" + changes;
      controller = &e.params;
    }
    if (!e.actuation.empty()) {
      const std::string changes = paramMap(choicesFirst(actuationSpecs(e.actuation)), e.actuation,
                                           actuation, *s.model, field + ".actuation", "      ");
      out += changes.empty() ? "    actuation: {}\n" : "    actuation:\n" + changes;
      actuation = &e.actuation;
    }
    if (e.gait) out += "    gait:\n" + gaitKeys(*e.gait, "      ", field + ".gait");
    if (e.stop_walking) out += "    stop_walking: true\n";
  }
  return out;
}

std::string actuationSection(const Scenario& s) {
  return "actuation:\n" + paramMap(choicesFirst(actuationSpecs(s.actuation.params)),
                                   s.actuation.params, nullptr, *s.model, "actuation", "  ");
}

const char* presetName(CameraPreset p) {
  switch (p) {
    case CameraPreset::Side: return "side";
    case CameraPreset::Front: return "front";
    case CameraPreset::FollowCom: return "follow";
    case CameraPreset::Free: return "free";
  }
  return "free";
}

}  // namespace

std::string scenarioYaml(const Scenario& s, const fs::path& yaml_dir, const std::string& csv_stem,
                         std::vector<WrittenFile>& extra_files) {
  if (!s.model) unwritable("robot", "the scenario has no model");
  std::string out = "# written by pushsim (engine/scenario/scenario_writer.cpp)\n";
  out += "name: " + quoted(s.name) + "\n";
  out += "description: " + quoted(s.description) + "\n";
  out += robotSection(s, yaml_dir);
  out += worldSection(s);
  out += "duration: " + number(s.duration, "duration") + "\n";
  out += "seed: " + std::to_string(s.seed) + "\n";
  out += gaitSection(s);
  out += pushesSection(s, yaml_dir, csv_stem, extra_files);
  out += faultsSection(s);
  out += motionsSection(s);
  out += controllerSection(s);
  out += eventsSection(s);
  out += actuationSection(s);
  out += "fall: {min_base_height: " + number(s.fall.min_base_height, "fall.min_base_height") +
         ", continue_after: " + number(s.fall.continue_after, "fall.continue_after") +
         ", wall_contact: " + (s.fall.wall_contact ? "true" : "false") + "}\n";
  out += std::string("output: {log: ") + (s.output.log ? "true" : "false") +
         ", log_every: " + std::to_string(s.output.log_every) + "}\n";
  const CameraPresetDef& c = s.camera;
  out += std::string("camera: {preset: ") + presetName(c.preset) +
         ", target: " + vector3(c.p_WTarget, "camera.target") +
         ", yaw: " + number(c.yaw_deg, "camera.yaw") + ", pitch: " + number(c.pitch_deg, "camera.pitch") +
         ", distance: " + number(c.distance, "camera.distance") +
         ", fov: " + number(c.fovy_deg, "camera.fov") + "}\n";
  return out;
}

void writeScenario(const Scenario& scenario, const fs::path& path) {
  const fs::path dir = fs::absolute(path).parent_path();
  std::vector<WrittenFile> extra;
  const std::string yaml = scenarioYaml(scenario, dir, path.stem().string(), extra);
  fs::create_directories(dir);
  for (const WrittenFile& f : extra) {
    writeFileAtomic(f.path.is_absolute() ? f.path : dir / f.path, f.contents);
  }
  writeFileAtomic(path, yaml);
}

}  // namespace pushsim::engine
