#include "engine/scenario/controller_context.hpp"

#include "engine/scenario/gait_section.hpp"

namespace pushsim::engine {

control::ControllerContext controllerContext(const Scenario& scenario) {
  control::ControllerContext ctx;
  ctx.model = scenario.model.get();
  ctx.q_ref = scenario.q0;
  ctx.dt = scenario.world.dt;
  ctx.left_support = scenario.left_support;
  ctx.right_support = scenario.right_support;
  ctx.left_sole_frame = scenario.world.left_sole_frame;
  ctx.right_sole_frame = scenario.world.right_sole_frame;
  ctx.motions = scenario.motions;
  ctx.walking_plan = scenario.walking_plan;
  // the wall's face on the robot's side (the base stands on it)
  ctx.wall = wallLineFacing(scenario.world.wall, scenario.q0.head<2>());
  if (scenario.gait) {
    ctx.wall_clearance = scenario.gait->wall_clearance;
    ctx.reach = scenario.gait->reach;
  }
  for (const ContactPointDef& c : scenario.world.contact_points) {
    ctx.contacts.push_back({c.p_W, c.normal_W.normalized(), c.friction});
  }
  ctx.left_hand_frame = scenario.world.left_hand_frame;
  ctx.trunk_frame = scenario.world.trunk_frame;
  ctx.right_hand_frame = scenario.world.right_hand_frame;
  ctx.joint_sensing = scenario.actuation.joint_sensing;
  if (scenario.actuation.torque_loop.source == control::TorqueSource::Hydraulic) {
    ctx.torque_loop = scenario.actuation.torque_loop;
  }
  return ctx;
}

}  // namespace pushsim::engine
