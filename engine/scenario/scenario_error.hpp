#pragma once
#include <stdexcept>

namespace pushsim::engine {

/// Bad input in a scenario or a file it references. what() starts with file:line:col when
/// known and names the key: "stand.yaml:12:5: world.dt: must be a positive period [s]".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pushsim::engine
