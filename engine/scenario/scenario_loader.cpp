#include "engine/scenario/scenario_loader.hpp"

#include <fnmatch.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

#include "control/actuator/actuation_params.hpp"
#include "control/controller/controller_registry.hpp"
#include "control/model/model_edit.hpp"
#include "control/model/urdf_parser.hpp"
#include "control/model/kinematics.hpp"
#include "engine/scenario/file_digests.hpp"
#include "engine/scenario/gait_section.hpp"
#include "engine/scenario/posture_file.hpp"
#include "engine/scenario/push_csv.hpp"
#include "engine/scenario/robot_description.hpp"
#include "engine/scenario/urdf_input.hpp"
#include "engine/scenario/yaml_reader.hpp"
#include "engine/world/random_pushes.hpp"

namespace pushsim::engine {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxContactPoints = 10000;
constexpr double kMaxPayloadMass = 1000.0;     // [kg], 16 times the shipped robot
constexpr double kMaxPayloadDistance = 10.0;  // [m] from the link frame

// FNV-1a over the bytes of every file the scenario reads; or, for a tree in memory, over its
// text and the digest of each file it reads, which a sweep's cases share (file_digests.hpp)
class ContentHash {
 public:
  explicit ContentHash(FileDigestCache* digests = nullptr) : digests_(digests) {}
  void addFile(const std::string& path) {
    if (digests_ != nullptr) {
      const std::uint64_t d = digests_->digest(path);
      addText(std::string(reinterpret_cast<const char*>(&d), sizeof(d)));
      return;
    }
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    addText(text.str());
  }
  void addText(const std::string& text) { hash_ = fnv1a(hash_, text); }
  std::uint64_t value() const { return hash_; }

 private:
  FileDigestCache* digests_;
  std::uint64_t hash_ = kFnvOffset;
};

class Loader {
 public:
  explicit Loader(const std::string& path, FileDigestCache* digests = nullptr)
      : path_(path), dir_(fs::path(path).parent_path()), hash_(digests) {}

  Scenario load() {
    // read first: it refuses a FIFO or a device, which hashing would block on or read for ever
    const YamlNode root = YamlNode::loadFile(path_);
    hash_.addFile(path_);
    return load(root);
  }

  // a tree held in memory is hashed as the text it emits: its overridden keys count
  Scenario loadTree(const YAML::Node& tree) {
    YAML::Emitter text;
    text << tree;
    hash_.addText(text.c_str());
    return load(YamlNode(tree, path_, ""));
  }

 private:
  Scenario load(const YamlNode& root) {
    root.expectMap({"name", "description", "robot", "world", "duration", "seed", "gait", "pushes",
                    "random_pushes", "faults", "motions", "controller", "events", "actuation", "fall",
                    "output", "camera"});
    Scenario s;
    s.path = path_;
    s.name = root.getString("name", fs::path(path_).stem().string());
    s.description = root.getString("description", "");
    loadRobot(root.child("robot"), s);
    if (root.has("world")) loadWorld(root.child("world"), s);
    s.duration = root.getDouble("duration", s.duration);
    if (!(s.duration > 0.0)) root.child("duration").fail("must be a positive time [s]");
    if (root.has("seed")) s.seed = root.child("seed").asUint64();
    // before the pushes: they may start at a phase of the gait
    if (root.has("gait")) loadGait(root.child("gait"), s);
    if (root.has("pushes")) {
      for (const YamlNode& p : root.child("pushes").items()) s.pushes.push_back(loadPush(p, s));
    }
    if (root.has("random_pushes")) loadRandomPushes(root.child("random_pushes"), s);
    if (root.has("faults")) {
      int k = 0;
      for (const YamlNode& f : root.child("faults").items()) s.faults.push_back(loadFault(f, s, k++));
    }
    if (root.has("motions")) {
      for (const YamlNode& m : root.child("motions").items()) s.motions.push_back(loadMotion(m, s));
    }
    if (root.has("actuation")) {
      const YamlNode actuation = root.child("actuation");
      loadActuation(&actuation, s);
    } else {
      loadActuation(nullptr, s);
    }
    if (root.has("controller")) {
      const YamlNode controller = root.child("controller");
      loadController(&controller, s);
    } else {
      loadController(nullptr, s);
    }
    if (s.walking_plan && s.controller.type != "walking_lqr") {
      root.child("gait").fail("the controller '" + s.controller.type +
                              "' does not walk: a gait needs controller.type walking_lqr");
    }
    if (root.has("events")) {
      // the values in force are carried from event to event: recomputed from every earlier
      // event, loading was quadratic (10,000 events took 12 s)
      InForce in_force{s.controller.params, s.actuation.params};
      for (const YamlNode& e : root.child("events").items()) {
        s.events.push_back(loadEvent(e, s, in_force));
        if (!s.events.back().params.empty()) in_force.controller = s.events.back().params;
        if (!s.events.back().actuation.empty()) in_force.actuation = s.events.back().actuation;
      }
    }
    if (root.has("fall")) loadFall(root.child("fall"), s.fall);
    if (root.has("output")) loadOutput(root.child("output"), s.output);
    if (root.has("camera")) loadCamera(root.child("camera"), s.camera);
    s.hash = hash_.value();
    return s;
  }

  std::string resolve(const YamlNode& node) const {
    const fs::path p(node.asString());
    const fs::path full = p.is_absolute() ? p : dir_ / p;
    std::error_code ec;
    const fs::file_status st = fs::status(full, ec);
    if (!fs::exists(st)) node.fail("file '" + full.string() + "' does not exist");
    if (fs::is_directory(st)) node.fail("'" + full.string() + "' is a folder, not a file");
    if (!fs::is_regular_file(st)) node.fail("'" + full.string() + "' is not a regular file (a device, FIFO or socket)");
    return full.lexically_normal().string();
  }

  void loadRobot(const YamlNode& robot, Scenario& s) {
    robot.expectMap({"urdf", "postures", "posture", "joints", "base_position", "payloads"});
    s.urdf_path = resolve(robot.child("urdf"));
    // robot.yaml beside the URDF: package paths, locked joints, frames, postures file
    const RobotDescription description = loadRobotDescription(s.urdf_path);
    control::Model model;
    try {
      model = loadUrdfInput(s.urdf_path, urdfOptions(description));
    } catch (const control::UrdfError& e) {
      throw ScenarioError(robot.child("urdf").where() + ": robot.urdf: " + e.what());
    } catch (const ScenarioError& e) {
      throw ScenarioError(robot.child("urdf").where() + ": robot.urdf: " + e.what());
    }
    model = applyRobotDescription(description, std::move(model));
    s.robot_description = description.path;
    s.joint_groups = description.joint_groups;
    s.world.left_sole_frame = description.feet[0].frame;
    s.world.right_sole_frame = description.feet[1].frame;
    s.world.left_hand_frame = description.hands[0].frame;
    s.world.right_hand_frame = description.hands[1].frame;
    s.world.trunk_frame = description.trunk_frame;
    if (robot.has("payloads")) {
      for (const YamlNode& p : robot.child("payloads").items()) {
        p.expectMap({"link", "mass", "position"});
        const std::string link = p.child("link").asString();
        const int frame = model.findFrame(link);
        if (frame < 0) p.child("link").fail("the robot has no link '" + link + "'");
        // bounded so that the dynamics stay finite: 1e308 kg, or a point 1e200 m away, gave a
        // NaN balance residual blamed on the controller
        const double mass = p.child("mass").asDouble();
        if (!(mass > 0.0 && mass <= kMaxPayloadMass)) p.child("mass").fail("must be in (0, 1000] kg");
        const Eigen::Vector3d position = p.getVector3("position", Eigen::Vector3d::Zero());
        if (!(position.norm() <= kMaxPayloadDistance)) p.child("position").fail("must lie within 10 m of the link frame");
        model = control::addPointMass(model, frame, mass, position);
      }
    }
    s.model = std::make_shared<const control::Model>(std::move(model));
    hash_.addFile(s.urdf_path);
    if (!description.path.empty()) hash_.addFile(description.path);
    for (const control::Geometry& g : s.model->visuals) {
      if (g.shape.type == control::Shape::Type::Mesh) hash_.addFile(g.shape.mesh_path);
    }
    const std::string postures =
        robot.has("postures") ? resolve(robot.child("postures")) : description.postures;
    s.posture_name = robot.getString("posture", "stand");
    // the default file is an assumption of ours: say so, and what it must hold
    if (!robot.has("postures") && !description.postures_given && !fs::exists(postures)) {
      robot.child("urdf").fail("the robot has no postures file: robot.postures is not set and its default, '" +
                               postures + "' (postures.yaml beside the URDF), does not exist; give robot.postures, "
                               "a YAML map 'postures:' of named postures, each with support, base_position, "
                               "base_orientation [w, x, y, z] and joints (assets/humanoid/postures.yaml is one), "
                               "or name it in robot.yaml beside the URDF (postures: <file>)");
    }
    const Posture posture = loadPosture(postures, s.posture_name, *s.model);
    hash_.addFile(postures);
    s.q0 = posture.q;
    s.left_support = posture.left_support;
    s.right_support = posture.right_support;
    if (robot.has("joints")) {
      for (const auto& [joint, value] : robot.child("joints").entries()) {
        const int j = s.model->findJoint(joint);
        if (j < 0) value.fail("the robot has no joint '" + joint + "'");
        const double angle = value.asDouble();
        const control::JointLimits& lim = s.model->bodies[j + 1].limits;
        if (angle < lim.lower || angle > lim.upper) {
          value.fail("outside the joint limits [" + std::to_string(lim.lower) + ", " +
                     std::to_string(lim.upper) + "] rad");
        }
        s.q0[7 + j] = angle;
      }
    }
    if (robot.has("base_position")) s.q0.head<3>() = robot.child("base_position").asVector3();
  }

  void loadGait(const YamlNode& node, Scenario& s) {
    const control::GaitDef def = loadGaitSection(node);
    if (!s.left_support || !s.right_support) node.fail("walking starts from a posture on both feet");
    control::Data data(*s.model);
    control::forwardKinematics(*s.model, data, s.q0);
    control::SolePose2 start[2];
    const std::string* soles[2] = {&s.world.left_sole_frame, &s.world.right_sole_frame};
    for (int i = 0; i < 2; ++i) {
      const int frame = s.model->findFrame(*soles[i]);
      if (frame < 0) node.fail("the robot has no sole frame '" + *soles[i] + "'");
      const Eigen::Isometry3d X = control::framePlacement(*s.model, data, frame);
      start[i].p_W = X.translation().head<2>();
      start[i].yaw = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
    }
    const Eigen::Vector2d mid = 0.5 * (start[0].p_W + start[1].p_W);
    auto plan = std::make_shared<control::FootstepPlan>(
        makeScenarioFootstepPlan(node, def, start, wallLineFacing(s.world.wall, mid)));
    s.gait = def;
    s.gait_timeline = std::make_shared<const control::GaitTimeline>(control::makeGaitTimeline(*plan));
    s.walking_plan = std::move(plan);
  }

  // a push's start: a time, or a phase of the gait ("40 % into the third left single
  // support"), optionally shifted by an offset
  double loadPushStart(const YamlNode& node, const Scenario& s) {
    if (!node.isMap()) {
      const double t = node.asDouble();
      if (t < 0.0) node.fail("must be >= 0 [s]");
      return t;
    }
    node.expectMap({"phase", "fraction", "step", "offset"});
    if (!s.gait_timeline) node.fail("a start at a gait phase needs a gait section before the pushes");
    const YamlNode phase = node.child("phase");
    const std::optional<control::GaitPhaseType> type = control::parseGaitPhaseType(phase.asString());
    if (!type) {
      phase.fail("expected double_support, left_single_support or right_single_support, got '" +
                 phase.asString() + "'");
    }
    control::PhaseTrigger trigger;
    trigger.type = *type;
    trigger.fraction = node.getDouble("fraction", 0.0);
    trigger.occurrence = node.getInt("step", 1);
    double t = 0.0;
    try {
      t = control::resolvePhaseTrigger(*s.gait_timeline, trigger);
    } catch (const std::invalid_argument& e) {
      node.fail(e.what());
    }
    t += node.getDouble("offset", 0.0);
    if (!(t >= 0.0)) node.fail("the phase and offset give a start before 0 s");
    return t;
  }

  void loadWorld(const YamlNode& w, Scenario& s) {
    WorldDef& def = s.world;
    w.expectMap({"dt", "substeps", "solver_iterations", "gravity", "collision_margin", "ground",
                 "wall", "contact_points"});
    def.dt = w.getDouble("dt", def.dt);
    // below 10 us (100 kHz) a run is millions of ticks per simulated second
    if (!(def.dt >= 1e-5 && def.dt <= 0.05)) w.child("dt").fail("must be a period in [1e-5, 0.05] s");
    def.substeps = w.getInt("substeps", def.substeps);
    if (def.substeps < 1 || def.substeps > 100) w.child("substeps").fail("must be in 1..100");
    def.solver_iterations = w.getInt("solver_iterations", def.solver_iterations);
    if (def.solver_iterations < 1 || def.solver_iterations > 1000) {
      w.child("solver_iterations").fail("must be in 1..1000");
    }
    def.gravity_W = w.getVector3("gravity", def.gravity_W);
    def.collision_margin = w.getDouble("collision_margin", def.collision_margin);
    if (def.collision_margin < 0.0 || def.collision_margin >= 0.05) {
      w.child("collision_margin").fail("must be in [0, 0.05) m");
    }
    if (w.has("ground")) {
      const YamlNode g = w.child("ground");
      g.expectMap({"friction", "restitution"});
      def.ground.friction = g.getDouble("friction", def.ground.friction);
      if (def.ground.friction < 0.0) g.child("friction").fail("must be >= 0");
      def.ground.restitution = g.getDouble("restitution", def.ground.restitution);
      if (def.ground.restitution < 0.0 || def.ground.restitution > 1.0) {
        g.child("restitution").fail("must be in [0, 1]");
      }
    }
    if (w.has("wall")) {
      const YamlNode wall = w.child("wall");
      wall.expectMap({"enabled", "position", "yaw", "size", "friction"});
      def.wall.enabled = wall.getBool("enabled", def.wall.enabled);
      def.wall.p_WCenter = wall.getVector3("position", def.wall.p_WCenter);
      def.wall.yaw = wall.getDouble("yaw", def.wall.yaw);
      def.wall.size = wall.getVector3("size", def.wall.size);
      if ((def.wall.size.array() <= 0.0).any()) wall.child("size").fail("must be positive [m]");
      def.wall.friction = wall.getDouble("friction", def.wall.friction);
      if (def.wall.friction < 0.0) wall.child("friction").fail("must be >= 0");
    }
    if (w.has("contact_points")) loadContactPoints(w.child("contact_points"), s);
  }

  void loadContactPoints(const YamlNode& c, Scenario& s) {
    c.expectMap({"grid", "points", "lookahead"});
    WorldDef& def = s.world;
    if (c.has("lookahead")) {
      def.contact_reach_lookahead = c.getDouble("lookahead", 0.0);
      if (!(def.contact_reach_lookahead >= 0.0 && def.contact_reach_lookahead <= 2.0)) {
        c.child("lookahead").fail("must be in [0, 2] [s]");
      }
    }
    if (c.has("grid")) {
      const YamlNode g = c.child("grid");
      if (!def.wall.enabled) g.fail("a contact grid needs an enabled wall");
      g.expectMap({"along", "height", "friction"});
      auto range = [](const YamlNode& n, double& lo, double& hi, int& count) {
        const std::vector<YamlNode> xs = n.items();
        if (xs.size() != 3) n.fail("expected [first, last, count]");
        lo = xs[0].asDouble();
        hi = xs[1].asDouble();
        count = xs[2].asInt();
        if (count < 1 || count > 100) xs[2].fail("count must be in 1..100");
        if (count > 1 && !(hi > lo)) n.fail("last must be greater than first");
      };
      double a0, a1, h0, h1;
      int na, nh;
      range(g.child("along"), a0, a1, na);
      range(g.child("height"), h0, h1, nh);
      const double mu = g.getDouble("friction", def.wall.friction);
      if (mu < 0.0) g.child("friction").fail("must be >= 0");
      const Eigen::Matrix3d R = Eigen::AngleAxisd(def.wall.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      // the face that looks at the robot's starting position
      Eigen::Vector3d n = R.col(1);
      const Eigen::Vector3d to_robot = s.q0.head<3>() - def.wall.p_WCenter;
      if (n.dot(to_robot) < 0.0) n = -n;
      for (int i = 0; i < na; ++i) {
        const double a = na == 1 ? a0 : a0 + (a1 - a0) * i / (na - 1);
        if (std::abs(a) > 0.5 * def.wall.size.x()) g.child("along").fail("points run off the wall");
        for (int k = 0; k < nh; ++k) {
          const double h = nh == 1 ? h0 : h0 + (h1 - h0) * k / (nh - 1);
          const double bottom = def.wall.p_WCenter.z() - 0.5 * def.wall.size.z();
          if (h < bottom || h > bottom + def.wall.size.z()) {
            g.child("height").fail("points lie above or below the wall");
          }
          ContactPointDef p;
          p.p_W = def.wall.p_WCenter + a * R.col(0) + 0.5 * def.wall.size.y() * n;
          p.p_W.z() = h;
          p.normal_W = n;
          p.friction = mu;
          def.contact_points.push_back(p);
        }
      }
    }
    if (c.has("points")) {
      const YamlNode points = c.child("points");
      // as many as the largest grid (100 x 100): the hand's reach check looks at every point
      // each tick, so a list without end would make every tick without end
      const std::size_t count = points.isSequence() ? points.raw().size() : 0;
      if (def.contact_points.size() + count > kMaxContactPoints) {
        points.fail(std::to_string(count) + " points" +
                    (def.contact_points.empty() ? "" : " and " + std::to_string(def.contact_points.size()) + " from the grid") +
                    ": at most " + std::to_string(kMaxContactPoints) + " contact points in all");
      }
      for (const YamlNode& p : points.items()) {
        p.expectMap({"position", "normal", "friction"});
        ContactPointDef point;
        point.p_W = p.child("position").asVector3();
        point.normal_W = p.child("normal").asVector3();
        // the plain norm of [1e308, 1e308, 0] overflows (the normal became zero): stableNorm
        // then; otherwise the plain one, which a written scenario reads back bit for bit
        const double plain = point.normal_W.norm();
        const double length = std::isfinite(plain) ? plain : point.normal_W.stableNorm();
        if (length < 1e-9) p.child("normal").fail("must be non-zero");
        point.normal_W /= length;
        point.friction = p.getDouble("friction", def.wall.friction);
        if (point.friction < 0.0) p.child("friction").fail("must be >= 0");
        def.contact_points.push_back(point);
      }
    }
    // checked after the points, on what they gave: an empty list has nothing to look at either
    if (c.has("lookahead") && def.contact_points.empty()) {
      c.child("lookahead").fail("needs contact points (grid or points)");
    }
  }

  // a number (fixed) or [min, max]
  static std::pair<double, double> loadRange(const YamlNode& node) {
    if (!node.isSequence()) {
      const double x = node.asDouble();
      return {x, x};
    }
    const std::vector<YamlNode> v = node.items();
    if (v.size() != 2) node.fail("expected a number or [min, max]");
    const double lo = v[0].asDouble();
    const double hi = v[1].asDouble();
    if (hi < lo) node.fail("max below min");
    return {lo, hi};
  }

  void loadRandomPushes(const YamlNode& r, Scenario& s) {
    r.expectMap({"seed", "force", "duration", "interval", "start", "end", "directions", "cone", "links", "point"});
    RandomPushesDef def;
    def.seed = r.has("seed") ? r.child("seed").asUint64() : s.seed;
    std::tie(def.force_min, def.force_max) = loadRange(r.child("force"));
    if (def.force_min < 0.0) r.child("force").fail("must be >= 0 [N] (directions give the sign)");
    if (r.has("duration")) std::tie(def.duration_min, def.duration_max) = loadRange(r.child("duration"));
    if (!(def.duration_min > 0.0)) r.child("duration").fail("must be > 0 [s]");
    if (r.has("interval")) std::tie(def.interval_min, def.interval_max) = loadRange(r.child("interval"));
    if (def.interval_min < 0.0 || !(def.interval_max > 0.0)) r.child("interval").fail("must be >= 0 and not all 0 [s]");
    def.start = r.getDouble("start", def.start);
    if (def.start < 0.0) r.child("start").fail("must be >= 0 [s]");
    def.end = r.getDouble("end", s.duration);
    if (!(def.end > def.start)) r.child(r.has("end") ? "end" : "start").fail("the pushes' end must be after their start");
    if (r.has("directions") && r.has("cone")) r.child("cone").fail("give directions or a cone, not both");
    if (r.has("directions")) {
      for (const YamlNode& d : r.child("directions").items()) {
        const Eigen::Vector3d v = d.asVector3();
        if (v.norm() < 1e-9) d.fail("must be non-zero");
        def.directions.push_back(v.normalized());
      }
      if (def.directions.empty()) r.child("directions").fail("at least one direction");
    }
    if (r.has("cone")) {
      const YamlNode c = r.child("cone");
      c.expectMap({"axis", "half_angle"});
      def.cone_axis_W = c.child("axis").asVector3();
      if (def.cone_axis_W.norm() < 1e-9) c.child("axis").fail("must be non-zero");
      const double deg = c.child("half_angle").asDouble();
      if (deg < 0.0 || deg > 180.0) c.child("half_angle").fail("must be in [0, 180] [deg]");
      def.cone_half_angle = deg * 3.14159265358979323846 / 180.0;
    }
    if (r.has("links")) {
      for (const YamlNode& l : r.child("links").items()) {
        const std::string link = l.asString();
        if (s.model->findFrame(link) < 0) l.fail("the robot has no link '" + link + "'");
        def.links.push_back(link);
      }
      if (def.links.empty()) r.child("links").fail("at least one link");
    } else {
      // the robot's trunk (robot.yaml `trunk`; our humanoid's chest)
      if (s.model->findFrame(s.world.trunk_frame) < 0) {
        r.fail("links: the robot has no link '" + s.world.trunk_frame + "' (its trunk, the default): name the links");
      }
      def.links = {s.world.trunk_frame};
    }
    def.p_L = r.getVector3("point", def.p_L);
    std::vector<PushDef> pushes;
    try {
      pushes = generateRandomPushes(def);
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
    for (PushDef& p : pushes) s.pushes.push_back(std::move(p));
  }

  // a fault (engine/world/fault.hpp): its type decides which keys it takes
  FaultDef loadFault(const YamlNode& f, const Scenario& s, int index) {
    f.expectMap({"name", "type", "start", "duration", "joint", "foot", "link", "limit", "bias", "std_q",
                 "std_v", "seed", "friction", "mass"});
    FaultDef fault;
    fault.name = f.getString("name", "fault" + std::to_string(index));
    for (const FaultDef& other : s.faults) {
      if (other.name == fault.name) f.child("name").fail("another fault is named '" + fault.name + "'");
    }
    const YamlNode type = f.child("type");
    const std::optional<FaultType> t = parseFaultType(type.asString());
    if (!t) type.fail("expected one of " + std::string(faultTypeNames()) + ", got '" + type.asString() + "'");
    fault.type = *t;
    fault.start = loadPushStart(f.child("start"), s);
    if (f.has("duration")) {
      fault.duration = f.child("duration").asDouble();
      if (!(fault.duration > 0.0 && std::isfinite(fault.duration))) f.child("duration").fail("must be a finite time > 0 [s]");
    }
    // the keys each type takes; any other is an error, not ignored
    std::vector<std::string> keys;
    switch (fault.type) {
      case FaultType::TorqueLoss:
      case FaultType::SensorStuck: keys = {"joint"}; break;
      case FaultType::TorqueLimit: keys = {"joint", "limit"}; break;
      case FaultType::SensorBias: keys = {"joint", "bias"}; break;
      case FaultType::SensorNoise: keys = {"joint", "std_q", "std_v", "seed"}; break;
      case FaultType::FootSensorZero: keys = {"foot"}; break;
      case FaultType::Friction: keys = {"foot", "friction"}; break;
      case FaultType::Payload: keys = {"link", "mass"}; break;
    }
    for (const char* k : {"joint", "foot", "link", "limit", "bias", "std_q", "std_v", "seed", "friction", "mass"}) {
      if (f.has(k) && std::find(keys.begin(), keys.end(), k) == keys.end()) {
        f.child(k).fail(std::string("a ") + toString(fault.type) + " fault does not take '" + k + "'");
      }
    }
    for (const std::string& k : keys) {
      const bool optional = k == "seed" || k == "std_q" || k == "std_v";
      if (!optional && !f.has(k)) f.fail("a " + std::string(toString(fault.type)) + " fault needs '" + k + "'");
    }
    if (f.has("joint")) {
      fault.joint = f.child("joint").asString();
      if (s.model->findJoint(fault.joint) < 0) f.child("joint").fail("the robot has no actuated joint '" + fault.joint + "'");
    }
    if (f.has("foot")) fault.foot = f.child("foot").asString();
    if (f.has("link")) {
      fault.link = f.child("link").asString();
      if (s.model->findFrame(fault.link) < 0) f.child("link").fail("the robot has no link '" + fault.link + "'");
    }
    fault.limit = f.getDouble("limit", fault.limit);
    fault.bias = f.getDouble("bias", fault.bias);
    fault.std_q = f.getDouble("std_q", fault.std_q);
    fault.std_v = f.getDouble("std_v", fault.std_v);
    // a noise stream of its own, from the scenario's seed unless given
    fault.seed = f.has("seed") ? f.child("seed").asUint64() : s.seed + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(index + 1);
    fault.friction = f.getDouble("friction", fault.friction);
    fault.mass = f.getDouble("mass", fault.mass);
    if (fault.type == FaultType::SensorNoise && !f.has("std_q") && !f.has("std_v")) {
      f.fail("a sensor_noise fault needs std_q, std_v or both");
    }
    try {
      validateFaultDef(fault);
    } catch (const std::invalid_argument& e) {
      f.fail(e.what());
    }
    return fault;
  }

  PushDef loadPush(const YamlNode& p, const Scenario& s) {
    p.expectMap({"name", "link", "point", "direction", "start", "profile", "force", "duration",
                 "file", "scale"});
    PushDef push;
    push.name = p.getString("name", "push" + std::to_string(push_count_++));
    push.link = p.child("link").asString();
    if (s.model->findFrame(push.link) < 0) {
      p.child("link").fail("the robot has no link '" + push.link + "'");
    }
    push.p_L = p.getVector3("point", push.p_L);
    push.start = loadPushStart(p.child("start"), s);
    const std::string profile = p.getString("profile", "constant");
    if (profile == "constant" || profile == "half_sine") {
      push.profile = profile == "constant" ? PushProfileType::Constant : PushProfileType::HalfSine;
      const YamlNode dir = p.child("direction");
      push.direction_W = dir.asVector3();
      if (push.direction_W.norm() < 1e-9) dir.fail("must be non-zero");
      push.direction_W.normalize();
      push.force = p.child("force").asDouble();
      if (push.force < 0.0) p.child("force").fail("must be >= 0 [N] (use direction for sign)");
      push.duration = p.child("duration").asDouble();
      if (!(push.duration > 0.0)) p.child("duration").fail("must be > 0 [s]");
      for (const char* k : {"file", "scale"}) {
        if (p.has(k)) p.child(k).fail(std::string("only recorded profiles take '") + k + "'");
      }
    } else if (profile == "recorded") {
      push.profile = PushProfileType::Recorded;
      const YamlNode file = p.child("file");
      const std::string csv = resolve(file);
      push.recorded = loadPushCsv(csv);
      hash_.addFile(csv);
      push.scale = p.getDouble("scale", 1.0);
      if (push.scale < 0.0) p.child("scale").fail("must be >= 0");
      for (const char* k : {"direction", "force", "duration"}) {
        if (p.has(k)) {
          p.child(k).fail(std::string("recorded profiles take their force from the CSV, not '") +
                          k + "'");
        }
      }
    } else {
      p.child("profile").fail("expected constant, half_sine or recorded, got '" + profile + "'");
    }
    try {
      validatePushDef(push);
    } catch (const std::invalid_argument& e) {
      p.fail(e.what());
    }
    return push;
  }

  // `node` is null when the scenario has no controller section: the defaults apply
  void loadController(const YamlNode* node, Scenario& s) {
    ControllerDef& def = s.controller;
    if (node != nullptr && node->has("type")) def.type = node->child("type").asString();
    const control::ControllerType* type = control::findControllerType(def.type);
    if (type == nullptr) {
      const std::string msg = "unknown controller '" + def.type + "' (available: " +
                              control::controllerTypeNames() + ")";
      if (node != nullptr && node->has("type")) node->child("type").fail(msg);
      throw ScenarioError(path_ + ": controller.type: " + msg);
    }
    const std::vector<control::ParamSpec> specs = type->params();
    const int nj = s.model->nj;
    def.params = control::defaultParams(specs, nj);
    if (node == nullptr) return;
    const YamlNode& c = *node;
    std::vector<std::string> allowed = {"type"};
    for (const control::ParamSpec& spec : specs) allowed.push_back(spec.key);
    c.expectMap(allowed);
    for (const auto& [key, value] : c.entries()) {
      if (key == "type") continue;
      const control::ParamSpec& spec = *control::findParam(specs, key);
      def.params[key] = parseParam(spec, value, s);
    }
    try {
      control::validateParams(specs, def.params, nj);
    } catch (const std::invalid_argument& e) {
      c.fail(e.what());
    }
  }

  // a scalar (broadcast), a full list, or for per-joint values a map of joint names or
  // glob patterns ("*_knee") to values, applied in file order
  static Eigen::VectorXd parseParam(const control::ParamSpec& spec, const YamlNode& node,
                                    const Scenario& s) {
    Eigen::VectorXd out =
        Eigen::VectorXd::Constant(control::paramSize(spec, s.model->nj), spec.default_value);
    parseParamInto(spec, node, s, out);
    return out;
  }

  // `out` holds the values before this node (defaults, or the value in force); map entries
  // change only the joints they match: a glob, or "@group" for a joint group of robot.yaml
  static void parseParamInto(const control::ParamSpec& spec, const YamlNode& node,
                             const Scenario& s, Eigen::VectorXd& out) {
    const control::Model& model = *s.model;
    const int n = control::paramSize(spec, model.nj);
    if (!spec.choices.empty()) {
      const std::string name = node.asString();
      for (std::size_t i = 0; i < spec.choices.size(); ++i) {
        if (spec.choices[i] == name) {
          out.setConstant(static_cast<double>(i));
          return;
        }
      }
      std::string list;
      for (const std::string& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
      node.fail("expected one of " + list + ", got '" + name + "'");
    }
    if (node.isScalar()) {
      out.setConstant(node.asDouble());
    } else if (node.isSequence()) {
      const Eigen::VectorXd v = node.asVector();
      if (v.size() != n) {
        node.fail("expected " + std::to_string(n) + " values, got " + std::to_string(v.size()));
      }
      out = v;
    } else if (node.isMap() && spec.shape == control::ParamSpec::Shape::PerJoint) {
      for (const auto& [pattern, value] : node.entries()) {
        const double x = value.asDouble();
        // each entry on its own: a later glob must not hide an earlier entry's bad value
        checkParamValue(spec, x, value);
        std::vector<std::string> globs{pattern};
        if (!pattern.empty() && pattern[0] == '@') {
          // a structured binding named in a lambda is C++20, which clang 14 (the fuzz build)
          // does not take
          const std::string& wanted = pattern;
          const auto group = std::find_if(s.joint_groups.begin(), s.joint_groups.end(),
                                          [&](const auto& g) { return "@" + g.first == wanted; });
          if (group == s.joint_groups.end()) {
            std::string names;
            for (const auto& g : s.joint_groups) names += (names.empty() ? "" : ", ") + g.first;
            value.fail("the robot has no joint group '" + pattern.substr(1) + "' (" +
                       (names.empty() ? std::string("no joint_groups in its robot.yaml") : "have: " + names) + ")");
          }
          globs = group->second;
        }
        bool matched = false;
        for (const std::string& glob : globs) {
          for (int j = 0; j < model.nj; ++j) {
            if (fnmatch(glob.c_str(), model.joint_names[j].c_str(), 0) == 0) {
              out[j] = x;
              matched = true;
            }
          }
        }
        if (!matched) value.fail("'" + pattern + "' matches no joint of the robot");
      }
    } else {
      node.fail("expected a number or a list of numbers");
    }
    for (Eigen::Index i = 0; i < out.size(); ++i) checkParamValue(spec, out[i], node);
  }

  static void checkParamValue(const control::ParamSpec& spec, double x, const YamlNode& node) {
    if (x < spec.min || x > spec.max) {
      node.fail("value " + std::to_string(x) + " is outside [" + std::to_string(spec.min) + ", " +
                std::to_string(spec.max) + "] " + spec.unit);
    }
    if (spec.integer && x != std::round(x)) node.fail("must be a whole number, got " + std::to_string(x));
  }

  // the controller and actuation parameters in force before an event
  struct InForce {
    control::ParamValues controller;
    control::ParamValues actuation;
  };

  // an event lists only the parameters it changes; the rest keep the values in force before it
  ControllerEvent loadEvent(const YamlNode& e, const Scenario& s, const InForce& in_force) {
    e.expectMap({"t", "controller", "actuation", "gait", "stop_walking"});
    ControllerEvent event;
    event.t = e.child("t").asDouble();
    if (event.t < 0.0) e.child("t").fail("must be >= 0 [s]");
    if (!s.events.empty() && event.t < s.events.back().t) {
      e.child("t").fail("events must be in time order");
    }
    if (!e.has("controller") && !e.has("actuation") && !e.has("gait") && !e.has("stop_walking")) {
      e.fail("changes nothing");
    }
    // a walk changed on the way (the GUI's gait panel): replanned when the event applies
    for (const char* key : {"gait", "stop_walking"}) {
      if (e.has(key) && s.controller.type != "walking_lqr") {
        e.child(key).fail("the controller '" + s.controller.type + "' does not walk: a gait change needs walking_lqr");
      }
    }
    if (e.has("gait") && e.has("stop_walking")) e.child("stop_walking").fail("an event changes the gait or stops the walk, not both");
    if (e.has("gait")) event.gait = loadGaitSection(e.child("gait"));
    if (e.has("stop_walking")) {
      event.stop_walking = e.child("stop_walking").asBool();
      if (!event.stop_walking) e.child("stop_walking").fail("is true or left out");
    }
    const control::ParamValues& controller = in_force.controller;
    const control::ParamValues& actuation = in_force.actuation;
    if (e.has("controller")) {
      const control::ControllerType* type = control::findControllerType(s.controller.type);
      event.params = overrideParams(e.child("controller"), type->params(), controller, s);
    }
    if (e.has("actuation")) {
      const YamlNode a = e.child("actuation");
      control::ParamValues start = actuation;
      for (const char* key : {"loop", "sensing"}) {
        if (a.has(key)) {
          const auto specs = control::actuationParamSpecs(control::loopChoice(actuation),
                                                          control::sensingChoice(actuation));
          parseParamInto(*control::findParam(specs, key), a.child(key), s, start[key]);
        }
      }
      // a new choice brings its defaults, as at load and in the GUI's panel: `sensing: robot`
      // kept the ideal sensing's values (no noise, no filters) and changed nothing
      control::adoptChoiceDefaults(actuation, start, s.model->nj);
      const auto specs = control::actuationParamSpecs(control::loopChoice(start),
                                                      control::sensingChoice(start));
      event.actuation = overrideParams(a, specs, start, s);
      try {
        control::torqueLoopFromParams(event.actuation, s.model->effortLimits());
        control::jointSensingFromParams(event.actuation, 1.0 / s.world.dt, s.actuation.seed);
      } catch (const std::invalid_argument& err) {
        a.fail(err.what());
      }
    }
    return event;
  }

  static control::ParamValues overrideParams(const YamlNode& node,
                                             const std::vector<control::ParamSpec>& specs,
                                             control::ParamValues values, const Scenario& s) {
    std::vector<std::string> allowed;
    for (const control::ParamSpec& spec : specs) allowed.push_back(spec.key);
    node.expectMap(allowed);
    for (const auto& [key, value] : node.entries()) {
      parseParamInto(*control::findParam(specs, key), value, s, values[key]);
    }
    try {
      control::validateParams(specs, values, s.model->nj);
    } catch (const std::invalid_argument& err) {
      node.fail(err.what());
    }
    return values;
  }

  static control::JointMotion loadMotion(const YamlNode& m, const Scenario& s) {
    m.expectMap({"joint", "amplitude", "frequency", "start"});
    control::JointMotion motion;
    const std::string joint = m.child("joint").asString();
    motion.joint = s.model->findJoint(joint);
    if (motion.joint < 0) m.child("joint").fail("the robot has no joint '" + joint + "'");
    motion.amplitude = m.child("amplitude").asDouble();
    motion.frequency = m.child("frequency").asDouble();
    if (!(motion.frequency > 0.0)) m.child("frequency").fail("must be > 0 [Hz]");
    motion.start = m.getDouble("start", 0.0);
    if (motion.start < 0.0) m.child("start").fail("must be >= 0 [s]");
    return motion;
  }

  // the loop and sensing choices come first: they set the defaults of the other keys
  static void loadActuation(const YamlNode* node, Scenario& s) {
    ActuationDef& a = s.actuation;
    a.seed = s.seed * 6364136223846793005ull + 1442695040888963407ull;
    auto choiceOf = [&](const char* key, const std::vector<control::ParamSpec>& specs) {
      Eigen::VectorXd v = Eigen::VectorXd::Zero(1);
      if (node != nullptr && node->has(key)) {
        parseParamInto(*control::findParam(specs, key), node->child(key), s, v);
      }
      return static_cast<int>(v[0]);
    };
    const auto defaults =
        control::actuationParamSpecs(control::LoopChoice::Ideal, control::SensingChoice::Ideal);
    const auto specs = control::actuationParamSpecs(
        static_cast<control::LoopChoice>(choiceOf("loop", defaults)),
        static_cast<control::SensingChoice>(choiceOf("sensing", defaults)));
    a.params = control::defaultParams(specs, s.model->nj);
    if (node != nullptr) {
      std::vector<std::string> allowed;
      for (const control::ParamSpec& spec : specs) allowed.push_back(spec.key);
      node->expectMap(allowed);
      for (const auto& [key, value] : node->entries()) {
        parseParamInto(*control::findParam(specs, key), value, s, a.params[key]);
      }
    }
    try {
      control::validateParams(specs, a.params, s.model->nj);
      a.torque_loop = control::torqueLoopFromParams(a.params, s.model->effortLimits());
      a.joint_sensing = control::jointSensingFromParams(a.params, 1.0 / s.world.dt, a.seed);
    } catch (const std::invalid_argument& e) {
      if (node == nullptr) throw ScenarioError(s.path + ": actuation: " + e.what());
      node->fail(e.what());
    }
  }

  static void loadFall(const YamlNode& f, FallDef& def) {
    f.expectMap({"min_base_height", "continue_after", "wall_contact"});
    def.wall_contact = f.getBool("wall_contact", def.wall_contact);
    def.min_base_height = f.getDouble("min_base_height", def.min_base_height);
    if (def.min_base_height < 0.0) f.child("min_base_height").fail("must be >= 0 [m]");
    def.continue_after = f.getDouble("continue_after", def.continue_after);
    if (def.continue_after < 0.0) f.child("continue_after").fail("must be >= 0 [s]");
  }

  static void loadCamera(const YamlNode& c, CameraPresetDef& def) {
    c.expectMap({"preset", "target", "yaw", "pitch", "distance", "fov"});
    const std::string preset = c.getString("preset", "free");
    if (preset == "side") {
      def.preset = CameraPreset::Side;
    } else if (preset == "front") {
      def.preset = CameraPreset::Front;
    } else if (preset == "follow") {
      def.preset = CameraPreset::FollowCom;
    } else if (preset == "free") {
      def.preset = CameraPreset::Free;
    } else {
      c.child("preset").fail("expected side, front, follow or free, got '" + preset + "'");
    }
    def.p_WTarget = c.getVector3("target", def.p_WTarget);
    def.yaw_deg = c.getDouble("yaw", def.yaw_deg);
    def.pitch_deg = c.getDouble("pitch", def.pitch_deg);
    if (std::abs(def.pitch_deg) >= 89.0) c.child("pitch").fail("must be within (-89, 89) deg");
    def.distance = c.getDouble("distance", def.distance);
    if (!(def.distance > 0.0)) c.child("distance").fail("must be > 0 [m]");
    def.fovy_deg = c.getDouble("fov", def.fovy_deg);
    if (!(def.fovy_deg > 1.0 && def.fovy_deg < 170.0)) c.child("fov").fail("must be in (1, 170) deg");
  }

  static void loadOutput(const YamlNode& o, OutputDef& def) {
    o.expectMap({"log_every", "log"});
    def.log_every = o.getInt("log_every", def.log_every);
    if (def.log_every < 1) o.child("log_every").fail("must be >= 1 tick");
    def.log = o.getBool("log", def.log);
  }

  std::string path_;
  fs::path dir_;
  ContentHash hash_;
  int push_count_ = 0;
};

}  // namespace

Scenario loadScenario(const std::string& path) { return Loader(path).load(); }

Scenario loadScenarioTree(const YAML::Node& tree, const std::string& path, FileDigestCache* digests) {
  if (digests != nullptr) return Loader(path, digests).loadTree(tree);
  FileDigestCache once;
  return Loader(path, &once).loadTree(tree);
}

}  // namespace pushsim::engine
