#include "app/sweep/sweep_spec.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "control/random/splitmix64.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/scenario/yaml_reader.hpp"

namespace pushsim::app {
namespace {

namespace fs = std::filesystem;
using engine::YamlNode;

std::uint64_t fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text.str()) h = (h ^ c) * 1099511628211ull;
  return h;
}

YAML::Node numberNode(double x) {
  std::string text;
  engine::appendNumber(text, x);
  return YAML::Node(text);
}

// from + k step up to `to`: each value computed from k, never accumulated, so that the
// last one is `to` itself when the step divides the span
std::vector<YAML::Node> rangeValues(const YamlNode& r) {
  r.expectMap({"from", "to", "step"});
  const double from = r.child("from").asDouble();
  const double to = r.child("to").asDouble();
  const double step = r.child("step").asDouble();
  if (step == 0.0) r.child("step").fail("must not be 0");
  if ((to - from) * step < 0.0) r.child("step").fail("goes away from 'to': its sign must be that of to - from");
  const double span = (to - from) / step;
  if (!(span < static_cast<double>(kMaxSweepCases))) r.child("step").fail("gives more than 1000000 values");
  // a span within rounding of a whole number includes `to`
  const auto count = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
  std::vector<YAML::Node> out;
  for (std::size_t k = 0; k < count; ++k) {
    const double x = k + 1 == count && std::abs(span - (count - 1)) < 1e-9 ? to : from + static_cast<double>(k) * step;
    out.push_back(numberNode(x));
  }
  return out;
}

// `count` uniform samples in [min, max) (or log-uniform), the same for the same seed
std::vector<YAML::Node> randomValues(const YamlNode& r, std::uint64_t seed, std::size_t axis) {
  r.expectMap({"count", "min", "max", "log"});
  const int count = r.child("count").asInt();
  if (count < 1 || count > 100000) r.child("count").fail("must be in 1..100000");
  const double lo = r.child("min").asDouble();
  const double hi = r.child("max").asDouble();
  if (!(hi > lo)) r.child("max").fail("must be greater than min");
  const bool log = r.getBool("log", false);
  if (log && !(lo > 0.0)) r.child("min").fail("must be > 0 for log-uniform samples");
  std::uint64_t state = seed ^ (0xd1b54a32d192ed03ull * (axis + 1));
  std::vector<YAML::Node> out;
  for (int k = 0; k < count; ++k) {
    const double u = control::unitInterval(control::splitMix64(state));
    const double x = log ? std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo))) : lo + u * (hi - lo);
    out.push_back(numberNode(x));
  }
  return out;
}

SweepAxis loadAxis(const YamlNode& a, std::size_t index, std::uint64_t seed, CaseKind kind) {
  a.expectMap({"key", "name", "values", "range", "random"});
  SweepAxis axis;
  axis.where = a.where() + ": " + a.path();
  const YamlNode key = a.child("key");
  axis.key = key.asString();
  axis.column = a.getString("name", axis.key);
  // push.X is a shorthand for pushes[0].X, except the two keys that need converting
  std::string path = axis.key;
  if (axis.key == "push.magnitude") {
    if (kind == CaseKind::MaxImpulse) key.fail("a max_impulse case searches the magnitude; it cannot be an axis");
    axis.target = AxisTarget::PushMagnitude;
    path = "pushes[0].force";
  } else if (axis.key == "push.direction") {
    axis.target = AxisTarget::PushDirection;
    path = "pushes[0].direction";
  } else if (axis.key.rfind("push.", 0) == 0) {
    path = "pushes[0]." + axis.key.substr(5);
  }
  try {
    axis.path = parseKeyPath(path);
  } catch (const std::invalid_argument& e) {
    key.fail(e.what());
  }
  const int forms = a.has("values") + a.has("range") + a.has("random");
  if (forms != 1) a.fail("give exactly one of values (a list), range {from, to, step} or random {count, min, max}");
  if (a.has("values")) {
    const YamlNode values = a.child("values");
    if (!values.isSequence()) values.fail("expected a list of values");
    for (const YamlNode& v : values.items()) axis.values.push_back(v.raw());
    if (axis.values.empty()) values.fail("is empty: an axis needs at least one value");
  } else if (a.has("range")) {
    axis.values = rangeValues(a.child("range"));
  } else {
    axis.values = randomValues(a.child("random"), seed, index);
  }
  // values the conversions cannot take are found here, with their line
  if (axis.target != AxisTarget::ScenarioKey && a.has("values")) {
    for (const YamlNode& v : a.child("values").items()) {
      if (axis.target == AxisTarget::PushMagnitude) {
        if (v.asDouble() < 0.0) v.fail("an impulse must be >= 0 [N s]");
      } else if (!v.isScalar()) {
        v.asVector3();  // 3D, or else an angle
      } else {
        v.asDouble();
      }
    }
  }
  return axis;
}

}  // namespace

const char* caseKindName(CaseKind kind) { return kind == CaseKind::Run ? "run" : "max_impulse"; }

SweepSpec loadSweepSpec(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  root.expectMap({"description", "scenario", "seed", "set", "kind", "outputs", "push", "search", "axes"});
  SweepSpec spec;
  spec.path = path;
  spec.hash = fileHash(path);
  if (root.has("seed")) spec.seed = root.child("seed").asUint64();

  const YamlNode scenario = root.child("scenario");
  const fs::path p(scenario.asString());
  const fs::path full = p.is_absolute() ? p : fs::path(path).parent_path() / p;
  std::error_code ec;
  if (!fs::is_regular_file(full, ec)) scenario.fail("file '" + full.string() + "' does not exist or is not a file");
  spec.scenario_path = full.lexically_normal().string();
  spec.scenario_tree = YAML::Clone(YamlNode::loadFile(spec.scenario_path).raw());
  if (!spec.scenario_tree.IsMap()) scenario.fail("'" + spec.scenario_path + "' is not a YAML map");

  const std::string kind = root.getString("kind", "run");
  if (kind == "run") {
    spec.kind = CaseKind::Run;
  } else if (kind == "max_impulse") {
    spec.kind = CaseKind::MaxImpulse;
  } else {
    root.child("kind").fail("expected run or max_impulse, got '" + kind + "'");
  }

  // the fixed changes first: axes override them
  if (root.has("set")) {
    for (const auto& [key, value] : root.child("set").entries()) {
      try {
        setKeyPath(spec.scenario_tree, parseKeyPath(key), value.raw());
      } catch (const std::invalid_argument& e) {
        value.fail(e.what());
      }
    }
  }

  if (spec.kind == CaseKind::Run) {
    for (const char* k : {"push", "search"}) {
      if (root.has(k)) root.child(k).fail(std::string("only max_impulse cases take '") + k + "'");
    }
    std::vector<std::string> fields = {"fell", "fall_time", "max_com_deviation", "final_com_deviation"};
    if (root.has("outputs")) {
      fields.clear();
      for (const YamlNode& f : root.child("outputs").items()) {
        const std::string field = f.asString();
        if (field == "wall_time" || field == "real_time_factor") {
          f.fail("'" + field + "' differs between equal runs; every row has the case's wall_time as its last column");
        }
        if (field == "status") f.fail("the status is the outcome column of every row");
        try {
          spec.outputs.push_back({field, parseKeyPath(field)});
        } catch (const std::invalid_argument& e) {
          f.fail(e.what());
        }
      }
      if (spec.outputs.empty()) root.child("outputs").fail("is empty: name at least one summary.json field");
    } else {
      for (const std::string& f : fields) spec.outputs.push_back({f, parseKeyPath(f)});
    }
  } else {
    if (root.has("outputs")) root.child("outputs").fail("only run cases take 'outputs' (max_impulse reports its bracket)");
    // the push searched for, in the scenario's push format without a force: it replaces the
    // scenario's pushes, so the loader checks it and resolves a gait-phase start
    const YamlNode push = root.child("push");
    push.expectMap({"link", "point", "direction", "start", "duration"});
    for (const char* k : {"link", "direction", "start", "duration"}) push.child(k);
    YAML::Node template_push = YAML::Clone(push.raw());
    template_push["name"] = "max_impulse";
    template_push["profile"] = "constant";
    template_push["force"] = 0;
    YAML::Node pushes(YAML::NodeType::Sequence);
    pushes.push_back(template_push);
    spec.scenario_tree["pushes"] = pushes;
    if (root.has("search")) {
      const YamlNode s = root.child("search");
      s.expectMap({"max_impulse", "tolerance", "scan", "settle", "com_tolerance"});
      spec.search.max_impulse = s.getDouble("max_impulse", spec.search.max_impulse);
      if (!(spec.search.max_impulse > 0.0)) s.child("max_impulse").fail("must be > 0 [N s]");
      spec.search.tolerance = s.getDouble("tolerance", spec.search.tolerance);
      if (!(spec.search.tolerance > 0.0)) s.child("tolerance").fail("must be > 0 [N s]");
      spec.search.scan = s.getInt("scan", spec.search.scan);
      if (spec.search.scan < 0 || spec.search.scan > 1000) s.child("scan").fail("must be in 0..1000");
      spec.search.settle = s.getDouble("settle", spec.search.settle);
      if (!(spec.search.settle > 0.0)) s.child("settle").fail("must be > 0 [s]");
      spec.search.com_tolerance = s.getDouble("com_tolerance", spec.search.com_tolerance);
      if (!(spec.search.com_tolerance > 0.0)) s.child("com_tolerance").fail("must be > 0 [m]");
    }
    // one trial at a time: the cases run in parallel instead, and the bracket found must not
    // depend on how many cores the machine has
    spec.search.threads = 1;
  }

  if (root.has("axes")) {
    const std::vector<YamlNode> axes = root.child("axes").items();
    std::set<std::string> columns = {"case", "outcome", "wall_time"};
    for (const SummaryOutput& o : spec.outputs) columns.insert(o.field);
    for (const char* f : {"impulse_recovered", "impulse_failed", "trials", "capture_point_bound", "push_start"}) {
      columns.insert(f);
    }
    for (std::size_t i = 0; i < axes.size(); ++i) {
      spec.axes.push_back(loadAxis(axes[i], i, spec.seed, spec.kind));
      if (!columns.insert(spec.axes.back().column).second) {
        (axes[i].has("name") ? axes[i].child("name") : axes[i].child("key"))
            .fail("the column '" + spec.axes.back().column + "' is already in results.csv; give the axis another name");
      }
      const std::size_t n = spec.axes.back().values.size();
      if (spec.case_count > kMaxSweepCases / n) axes[i].fail("the axes expand to more than 1000000 cases");
      spec.case_count *= n;
    }
  }
  return spec;
}

}  // namespace pushsim::app
