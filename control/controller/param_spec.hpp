#pragma once
// Controller parameters described once, as data. The scenario loader parses and validates
// them from YAML, and the GUI generates its tuning panels from the same list.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace pushsim::control {

struct ParamSpec {
  enum class Shape {
    Scalar,    // one number
    PerJoint,  // one number per actuated joint; a scalar is broadcast
    Vector,    // exactly `size` numbers; a scalar is broadcast
  };
  std::string key;
  Shape shape = Shape::Scalar;
  int size = 1;               // Vector only
  double default_value = 0.0; // broadcast to every entry
  double min = 0.0;           // inclusive bounds of every entry
  double max = 0.0;
  std::string unit;           // e.g. "N m/rad"
  std::string help;           // one line for --help, README and GUI tooltips
  bool live = true;           // may change while the simulation runs
  // when not empty, the value is an index into `choices`, and YAML names the choice
  std::vector<std::string> choices = {};
  bool integer = false;       // every entry a whole number (a count, not a measure)
};

/// Parameter values by key; scalars have size 1.
using ParamValues = std::map<std::string, Eigen::VectorXd>;

/// The number of entries a spec holds for a model with nj joints.
inline int paramSize(const ParamSpec& spec, int nj) {
  switch (spec.shape) {
    case ParamSpec::Shape::Scalar: return 1;
    case ParamSpec::Shape::PerJoint: return nj;
    case ParamSpec::Shape::Vector: return spec.size;
  }
  return 1;
}

/// Values of every spec at its default.
ParamValues defaultParams(const std::vector<ParamSpec>& specs, int nj);

/// Values for `specs` (another controller type's, say): the defaults, with each entry of
/// `from` whose key and size match carried over, so that shared tuning (R, left_load_share,
/// ...) survives a change of type. @throws std::invalid_argument as validateParams.
ParamValues carryOverParams(const std::vector<ParamSpec>& specs, const ParamValues& from, int nj);

/// Checks sizes, finiteness and bounds of `values` against `specs`.
/// @throws std::invalid_argument naming the key and entry.
void validateParams(const std::vector<ParamSpec>& specs, const ParamValues& values, int nj);

/// The spec with this key, or nullptr.
const ParamSpec* findParam(const std::vector<ParamSpec>& specs, const std::string& key);

}  // namespace pushsim::control
