# walking (thesis ch. 4): contact phase, targets, whole-body reference and its feed-forward torque
target_sources(pushsim_control PRIVATE walking_phase.cpp walking_targets.cpp whole_body_ik.cpp
  feedforward_torque.cpp)
target_sources(pushsim_control PRIVATE swing_trajectory.cpp contact_estimator.cpp)
