#include "control/controller/controller_registry.hpp"

#include "control/controller/posture_pd.hpp"

namespace pushsim::control {

const std::vector<ControllerType>& controllerTypes() {
  static const std::vector<ControllerType> types = {
      {"pd_posture", "joint PD to the initial posture",
       [] { return PosturePd::paramSpecs(); },
       [](const ControllerContext& ctx, const ParamValues& p) -> std::unique_ptr<Controller> {
         return std::make_unique<PosturePd>(ctx, p);
       }},
  };
  return types;
}

const ControllerType* findControllerType(const std::string& name) {
  for (const ControllerType& t : controllerTypes()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

std::string controllerTypeNames() {
  std::string out;
  for (const ControllerType& t : controllerTypes()) out += (out.empty() ? "" : ", ") + t.name;
  return out;
}

}  // namespace pushsim::control
