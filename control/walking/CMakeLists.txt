# walking (thesis ch. 4)
# the plan: footsteps, their checks, the gait timeline, the ZMP reference
target_sources(pushsim_control PRIVATE
  footstep_plan.cpp footstep_checks.cpp gait_def.cpp gait_timeline.cpp zmp_reference.cpp)
# the CoM: cart-table model and ZMP preview control
target_sources(pushsim_control PRIVATE cart_table.cpp zmp_preview.cpp)
# the MPC of the CoM and the footsteps with ZMP slack (thesis sec. 5.3.1)
target_sources(pushsim_control PRIVATE footstep_mpc.cpp stance_box.cpp walking_mpc_planner.cpp step_timing.cpp)
# swing trajectories and the contact estimator
target_sources(pushsim_control PRIVATE swing_trajectory.cpp swing_retarget.cpp contact_estimator.cpp)
# the contact phase, the targets, the whole-body reference and its feed-forward torque
target_sources(pushsim_control PRIVATE walking_phase.cpp walking_targets.cpp whole_body_ik.cpp
  sole_wrench.cpp feedforward_torque.cpp)
# replanning a walk in progress (a gait changed live, a stop)
target_sources(pushsim_control PRIVATE footstep_replan.cpp)
