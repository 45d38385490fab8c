#include "engine/scenario/gait_section.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace pushsim::engine {
namespace {

using control::GaitPattern;

// keys every pattern takes
const std::vector<std::string> kCommonKeys = {
    "pattern", "steps", "single_support", "double_support", "start", "initial_double_support",
    "final_double_support", "wall_clearance", "reach"};

// the keys a pattern adds to the common ones
std::vector<std::string> patternKeys(GaitPattern p) {
  switch (p) {
    case GaitPattern::InPlace: return {"first_foot", "lift"};
    case GaitPattern::Forward:
    case GaitPattern::Backward:
    case GaitPattern::SidewaysLeft:
    case GaitPattern::SidewaysRight:
      return {"distance", "step_length", "step_width", "first_foot"};
    case GaitPattern::TurnLeft:
    case GaitPattern::TurnRight: return {"turn", "turn_radius", "step_width", "first_foot"};
    case GaitPattern::List: return {};
  }
  return {};
}

std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

control::Side parseSide(const YamlNode& node) {
  const std::string name = node.asString();
  if (name == "left") return control::Side::Left;
  if (name == "right") return control::Side::Right;
  node.fail("expected left or right, got '" + name + "'");
}

control::GaitListStep loadListStep(const YamlNode& s) {
  s.expectMap({"side", "x", "y", "yaw", "single_support", "double_support"});
  control::GaitListStep step;
  step.side = parseSide(s.child("side"));
  step.target_Start.p_W = Eigen::Vector2d(s.child("x").asDouble(), s.child("y").asDouble());
  step.target_Start.yaw = s.getDouble("yaw", 0.0);
  if (s.has("single_support")) step.single_support = s.child("single_support").asDouble();
  if (s.has("double_support")) step.double_support = s.child("double_support").asDouble();
  return step;
}

void loadReach(const YamlNode& r, control::StepReachDef& reach) {
  r.expectMap({"forward", "backward", "width_min", "width_max", "yaw_max"});
  reach.forward = r.getDouble("forward", reach.forward);
  reach.backward = r.getDouble("backward", reach.backward);
  reach.width_min = r.getDouble("width_min", reach.width_min);
  reach.width_max = r.getDouble("width_max", reach.width_max);
  reach.yaw_max = r.getDouble("yaw_max", reach.yaw_max);
}

// the node a problem's field names ("steps[2].single_support", "reach.width_min"), or the
// deepest one of its path that the file has (a default that breaks a rule has no node)
YamlNode nodeOf(const YamlNode& gait, const std::string& field) {
  YamlNode node = gait;
  std::size_t pos = 0;
  while (pos <= field.size()) {
    const std::size_t dot = std::min(field.find('.', pos), field.size());
    const std::string part = field.substr(pos, dot - pos);
    const std::size_t bracket = part.find('[');
    const std::string key = part.substr(0, bracket);
    if (!node.isMap() || !node.has(key)) return node;
    node = node.child(key);
    if (bracket != std::string::npos) {
      const std::size_t i = std::strtoul(part.c_str() + bracket + 1, nullptr, 10);
      if (!node.isSequence() || i >= node.raw().size()) return node;
      node = node.items()[i];
    }
    pos = dot + 1;
  }
  return node;
}

}  // namespace

control::GaitDef loadGaitSection(const YamlNode& gait) {
  std::vector<std::string> all = kCommonKeys;
  for (GaitPattern p : {GaitPattern::InPlace, GaitPattern::Forward, GaitPattern::TurnLeft}) {
    for (const std::string& k : patternKeys(p)) {
      if (std::find(all.begin(), all.end(), k) == all.end()) all.push_back(k);
    }
  }
  gait.expectMap(all);
  control::GaitDef def = control::defaultGaitDef();

  // the pattern decides which keys apply
  const YamlNode pattern_node = gait.child("pattern");
  const std::string pattern_name = pattern_node.asString();
  const std::optional<GaitPattern> pattern = control::parseGaitPattern(pattern_name);
  if (!pattern) {
    pattern_node.fail("expected in_place, forward, backward, sideways_left, sideways_right, "
                      "turn_left, turn_right or list, got '" + pattern_name + "'");
  }
  def.pattern = *pattern;
  std::vector<std::string> allowed = kCommonKeys;
  for (const std::string& k : patternKeys(def.pattern)) allowed.push_back(k);
  for (const auto& [key, value] : gait.entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      value.fail("does not apply to pattern " + pattern_name + " (it takes " + joined(allowed) + ")");
    }
  }

  // the steps: a count, a distance, or the list itself
  if (def.pattern == GaitPattern::List) {
    const YamlNode steps = gait.child("steps");
    if (!steps.isSequence()) steps.fail("pattern list expects a list of steps here");
    for (const YamlNode& s : steps.items()) def.list.push_back(loadListStep(s));
  } else {
    if (gait.has("steps") && gait.has("distance")) {
      gait.child("distance").fail("give steps or distance, not both");
    }
    if (gait.has("distance")) {
      def.distance = gait.child("distance").asDouble();
    } else if (gait.has("steps")) {
      const YamlNode steps = gait.child("steps");
      if (steps.isSequence()) steps.fail("a list of steps needs pattern: list");
      def.steps = steps.asInt();
    } else {
      const std::vector<std::string> keys = patternKeys(def.pattern);
      const bool distance = std::find(keys.begin(), keys.end(), "distance") != keys.end();
      gait.fail("pattern " + pattern_name + " needs steps" + (distance ? " or distance" : ""));
    }
  }

  def.step_length = gait.getDouble("step_length", def.step_length);
  if (gait.has("step_width")) def.step_width = gait.child("step_width").asDouble();
  def.turn = gait.getDouble("turn", def.turn);
  def.turn_radius = gait.getDouble("turn_radius", def.turn_radius);
  def.single_support = gait.getDouble("single_support", def.single_support);
  def.double_support = gait.getDouble("double_support", def.double_support);
  def.start = gait.getDouble("start", def.start);
  def.initial_double_support = gait.getDouble("initial_double_support", def.initial_double_support);
  def.final_double_support = gait.getDouble("final_double_support", def.final_double_support);
  def.wall_clearance = gait.getDouble("wall_clearance", def.wall_clearance);
  def.lift = gait.getBool("lift", def.lift);
  if (gait.has("first_foot")) {
    const YamlNode f = gait.child("first_foot");
    const std::optional<control::FirstFoot> first = control::parseFirstFoot(f.asString());
    if (!first) f.fail("expected auto, left or right, got '" + f.asString() + "'");
    def.first_foot = *first;
  }
  if (gait.has("reach")) loadReach(gait.child("reach"), def.reach);

  // ranges: the rules of control::GaitDef, reported at the key they name
  const std::vector<control::DefProblem> problems = control::gaitDefProblems(def);
  if (!problems.empty()) {
    const control::DefProblem& p = problems.front();
    const YamlNode node = nodeOf(gait, p.field);
    const std::string prefix = gait.path() + "." + p.field;
    // a field without a node of its own (a default) is named in the message
    node.fail(node.path() == prefix ? p.message : p.field + ": " + p.message);
  }
  return def;
}

std::optional<control::WallLine> wallLineFacing(const WallDef& wall, const Eigen::Vector2d& p_W) {
  if (!wall.enabled) return std::nullopt;
  // the wall's thickness runs along its frame's y axis
  const Eigen::Vector2d c_W = wall.p_WCenter.head<2>();
  Eigen::Vector2d n_W = Eigen::Rotation2Dd(wall.yaw) * Eigen::Vector2d::UnitY();
  if (n_W.dot(p_W - c_W) < 0.0) n_W = -n_W;
  return control::WallLine{c_W + 0.5 * wall.size.y() * n_W, n_W};
}

control::FootstepPlan makeScenarioFootstepPlan(const YamlNode& gait, const control::GaitDef& def,
                                               const control::SolePose2 start[2],
                                               const std::optional<control::WallLine>& wall) {
  control::FootstepPlan plan;
  std::vector<control::FootstepViolation> found;
  try {
    plan = control::makeFootstepPlan(def, start);
    found = control::checkFootstepPlan(plan, control::footstepCheckDef(def), wall);
  } catch (const std::invalid_argument& e) {
    gait.fail(e.what());
  }
  if (found.empty()) return plan;
  const control::FootstepViolation& v = found.front();
  std::string message = v.message;
  if (found.size() > 1) message += " (and " + std::to_string(found.size() - 1) + " more)";
  // a listed step has a node of its own
  if (def.pattern == GaitPattern::List && v.step >= 0 && gait.has("steps")) {
    const YamlNode steps = gait.child("steps");
    if (steps.isSequence() && static_cast<std::size_t>(v.step) < steps.raw().size()) {
      steps.items()[static_cast<std::size_t>(v.step)].fail(message);
    }
  }
  gait.fail(message);
}

}  // namespace pushsim::engine
