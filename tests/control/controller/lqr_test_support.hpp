#pragma once
// Shared set-up of the controller tests: shipped scenarios and the ControllerContext the
// SimLoop builds from them.
#include <string>

#include "control/controller/controller.hpp"
#include "engine/scenario/controller_context.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::control::testing {

inline const engine::Scenario& shippedScenario(const std::string& name) {
  static const engine::Scenario stand =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/lqr_stand.yaml"));
  static const engine::Scenario one_foot =
      engine::loadScenario(pushsim::testing::sourcePath("scenarios/single_support_push.yaml"));
  static const engine::Scenario sagittal = engine::loadScenario(
      pushsim::testing::sourcePath("scenarios/upper_body_disturbance_sagittal.yaml"));
  if (name == "stand") return stand;
  if (name == "one_foot") return one_foot;
  return sagittal;
}

inline ControllerContext contextOf(const engine::Scenario& s) { return engine::controllerContext(s); }

}  // namespace pushsim::control::testing
