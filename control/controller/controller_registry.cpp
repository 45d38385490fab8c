#include "control/controller/controller_registry.hpp"

#include "control/controller/lqr_controller.hpp"
#include "control/controller/pd_diag_controller.hpp"
#include "control/controller/posture_pd.hpp"
#include "control/controller/walking_controller.hpp"

namespace pushsim::control {

const std::vector<ControllerType>& controllerTypes() {
  static const std::vector<ControllerType> types = {
      {"pd_posture", "joint PD to the initial posture",
       [] { return PosturePd::paramSpecs(); },
       [](const ControllerContext& ctx, const ParamValues& p) -> std::unique_ptr<Controller> {
         return std::make_unique<PosturePd>(ctx, p);
       }},
      {"lqr", "contact-consistent full-dynamics LQR, cost on base pose and joints (thesis ch. 3)",
       [] { return lqrParamSpecs(LqrCost::Plain); },
       [](const ControllerContext& ctx, const ParamValues& p) -> std::unique_ptr<Controller> {
         return std::make_unique<LqrController>(ctx, LqrCost::Plain, p);
       }},
      {"lqr_momentum",
       "contact-consistent full-dynamics LQR, cost on CoM and centroidal momentum (eqs. 3.27-3.31)",
       [] { return lqrParamSpecs(LqrCost::Momentum); },
       [](const ControllerContext& ctx, const ParamValues& p) -> std::unique_ptr<Controller> {
         return std::make_unique<LqrController>(ctx, LqrCost::Momentum, p);
       }},
      {"pd_diag", "independent-joint PD with the diagonal of the lqr_momentum gains (thesis baseline)",
       [] { return PdDiagController::paramSpecs(); },
       [](const ControllerContext& ctx, const ParamValues& p) -> std::unique_ptr<Controller> {
         return std::make_unique<PdDiagController>(ctx, p);
       }},
      {"walking_lqr",
       "walking (thesis ch. 4): gait plan, ZMP preview control, whole-body IK and feed-forward, LQR "
       "gain library by contact state",
       [] { return WalkingController::paramSpecs(); },
       [](const ControllerContext& ctx, const ParamValues& p) -> std::unique_ptr<Controller> {
         return std::make_unique<WalkingController>(ctx, p);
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
