#pragma once
// The controller types a scenario can name, with their parameter lists.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/controller/controller.hpp"
#include "control/controller/param_spec.hpp"

namespace pushsim::control {

struct ControllerType {
  std::string name;  // the scenario's controller.type
  std::string help;
  std::function<std::vector<ParamSpec>()> params;
  std::function<std::unique_ptr<Controller>(const ControllerContext&, const ParamValues&)> make;
};

/// Every controller type, in a fixed order.
const std::vector<ControllerType>& controllerTypes();

/// The type with this name, or nullptr.
const ControllerType* findControllerType(const std::string& name);

/// A comma-separated list of the type names, for error messages.
std::string controllerTypeNames();

}  // namespace pushsim::control
