#include "app/sweep/sweep_cases.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/log/csv_writer.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

YAML::Node numberNode(double x) {
  std::string text;
  engine::appendNumber(text, x);
  return YAML::Node(text);
}

// a number written in the spec, or fail naming the axis
double numberOf(const YAML::Node& v, const SweepAxis& axis) {
  if (v.IsScalar() && v.Tag() != "!") {
    try {
      const double x = v.as<double>();
      if (std::isfinite(x)) return x;
    } catch (const YAML::Exception&) {
    }
  }
  throw std::invalid_argument(axis.key + ": expected a number, got " + axisValueText(v));
}

YAML::Node directionNode(const YAML::Node& v, const SweepAxis& axis) {
  if (v.IsSequence()) return v;  // 3D, checked by the loader
  // an angle in the ground plane from +x towards +y [deg]; multiples of 90 exactly on the axes
  const double deg = numberOf(v, axis);
  const double quarter = deg / 90.0;
  double c = std::cos(deg * kPi / 180.0), s = std::sin(deg * kPi / 180.0);
  if (quarter == std::round(quarter)) {
    const long q = ((static_cast<long>(quarter) % 4) + 4) % 4;
    c = q == 0 ? 1.0 : q == 2 ? -1.0 : 0.0;
    s = q == 1 ? 1.0 : q == 3 ? -1.0 : 0.0;
  }
  YAML::Node out(YAML::NodeType::Sequence);
  out.SetStyle(YAML::EmitterStyle::Flow);
  for (double x : {c, s, 0.0}) out.push_back(numberNode(x));
  return out;
}

std::string describeCase(const SweepSpec& spec, std::size_t id, const std::vector<std::size_t>& idx) {
  std::string out = "case " + std::to_string(id);
  if (spec.axes.empty()) return out;
  out += " (";
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    out += (a ? ", " : "") + spec.axes[a].key + " = " + axisValueText(spec.axes[a].values[idx[a]]);
  }
  return out + ")";
}

constexpr std::size_t kAllAxes = static_cast<std::size_t>(-1);

// the tree with every axis set, or only axis `only`
YAML::Node treeOf(const SweepSpec& spec, const std::vector<std::size_t>& indices, std::size_t only) {
  YAML::Node tree = YAML::Clone(spec.scenario_tree);
  for (AxisTarget pass : {AxisTarget::ScenarioKey, AxisTarget::PushDirection, AxisTarget::PushMagnitude}) {
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const SweepAxis& axis = spec.axes[a];
      if (axis.target != pass || (only != kAllAxes && a != only)) continue;
      const YAML::Node& value = axis.values[indices[a]];
      if (pass == AxisTarget::ScenarioKey) {
        setKeyPath(tree, axis.path, value);
      } else if (pass == AxisTarget::PushDirection) {
        setKeyPath(tree, axis.path, directionNode(value, axis));
      } else {
        const double impulse = numberOf(value, axis);
        const std::optional<YAML::Node> duration = findKeyPath(tree, parseKeyPath("pushes[0].duration"));
        if (!duration || !duration->IsScalar()) {
          throw std::invalid_argument("push.magnitude: pushes[0] has no duration to spread the impulse over");
        }
        const double d = duration->as<double>();
        if (!(d > 0.0)) throw std::invalid_argument("push.magnitude: pushes[0].duration must be > 0 [s]");
        const std::optional<YAML::Node> profile = findKeyPath(tree, parseKeyPath("pushes[0].profile"));
        const std::string shape = profile && profile->IsScalar() ? profile->Scalar() : "constant";
        if (shape != "constant" && shape != "half_sine") {
          throw std::invalid_argument("push.magnitude: needs a constant or half_sine pushes[0], not " + shape);
        }
        setKeyPath(tree, axis.path, numberNode(shape == "constant" ? impulse / d : kPi * impulse / (2.0 * d)));
      }
    }
  }
  return tree;
}

engine::Scenario loadIndices(const SweepSpec& spec, const std::vector<std::size_t>& idx,
                             std::size_t only = kAllAxes) {
  return engine::loadScenarioTree(treeOf(spec, idx, only), spec.scenario_path, spec.digests.get());
}

}  // namespace

std::vector<std::size_t> caseValueIndices(const SweepSpec& spec, std::size_t id) {
  std::vector<std::size_t> out(spec.axes.size());
  for (std::size_t a = spec.axes.size(); a-- > 0;) {
    const std::size_t n = spec.axes[a].values.size();
    out[a] = id % n;
    id /= n;
  }
  return out;
}

YAML::Node caseTree(const SweepSpec& spec, const std::vector<std::size_t>& indices) {
  return treeOf(spec, indices, kAllAxes);
}

engine::Scenario loadCaseScenario(const SweepSpec& spec, std::size_t id) {
  const std::vector<std::size_t> idx = caseValueIndices(spec, id);
  try {
    return loadIndices(spec, idx);
  } catch (const std::exception& e) {
    throw engine::ScenarioError(spec.path + ": " + describeCase(spec, id, idx) + ": " + e.what());
  }
}

void validateSweepAxes(const SweepSpec& spec) {
  std::vector<std::size_t> idx(spec.axes.size(), 0);
  auto blame = [&](std::size_t a, std::size_t k, const std::exception& e) {
    const SweepAxis& axis = spec.axes[a];
    throw engine::ScenarioError(axis.where + ": " + axis.key + " = " + axisValueText(axis.values[k]) + ": " + e.what());
  };
  try {
    loadIndices(spec, idx);
  } catch (const std::exception& first) {
    // the axis that fails on its own is the one to name
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      try {
        loadIndices(spec, idx, a);
      } catch (const std::exception& e) {
        blame(a, 0, e);
      }
    }
    throw engine::ScenarioError(spec.path + ": the scenario with every axis at its first value: " + first.what());
  }
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const SweepAxis& axis = spec.axes[a];
    for (std::size_t k = 1; k < axis.values.size(); ++k) {
      idx[a] = k;
      try {
        loadIndices(spec, idx);
      } catch (const std::exception& e) {
        blame(a, k, e);
      }
    }
    idx[a] = 0;
  }
}

std::vector<std::size_t> shardCases(std::size_t case_count, std::size_t index, std::size_t count) {
  if (count == 0 || index >= count) {
    throw std::invalid_argument("--shard: expected I/N with 0 <= I < N, got " + std::to_string(index) + "/" +
                                std::to_string(count));
  }
  std::vector<std::size_t> out;
  for (std::size_t id = index; id < case_count; id += count) out.push_back(id);
  return out;
}

std::string axisValueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

}  // namespace pushsim::app
