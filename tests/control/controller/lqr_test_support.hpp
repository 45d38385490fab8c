#pragma once
// Shared set-up of the controller tests: shipped scenarios and the ControllerContext the
// SimLoop builds from them.
#include <string>

#include "control/controller/controller.hpp"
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

inline ControllerContext contextOf(const engine::Scenario& s) {
  ControllerContext ctx;
  ctx.model = s.model.get();
  ctx.q_ref = s.q0;
  ctx.dt = s.world.dt;
  ctx.left_support = s.left_support;
  ctx.right_support = s.right_support;
  ctx.left_sole_frame = s.world.left_sole_frame;
  ctx.right_sole_frame = s.world.right_sole_frame;
  ctx.motions = s.motions;
  return ctx;
}

}  // namespace pushsim::control::testing
