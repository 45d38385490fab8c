#pragma once
// What a controller is built from, taken from a loaded scenario: the model, the reference
// posture, the control period, the support and sole frames, and the scripted motions.
#include "control/controller/controller.hpp"
#include "engine/scenario/scenario_def.hpp"

namespace pushsim::engine {

/// The context refers to the scenario's model: the scenario must outlive it.
control::ControllerContext controllerContext(const Scenario& scenario);

}  // namespace pushsim::engine
