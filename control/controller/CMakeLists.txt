target_sources(pushsim_control PRIVATE controller_registry.cpp param_spec.cpp posture_pd.cpp reference_motion.cpp
  support_contacts.cpp)
# LQR balance controllers (thesis ch. 3)
target_sources(pushsim_control PRIVATE lqr_params.cpp lqr_controller.cpp pd_diag_controller.cpp cop_guard.cpp
  contact_wrench_guard.cpp foot_guards.cpp one_foot_recovery.cpp support_switch.cpp
  gain_library.cpp)
# walking (thesis ch. 4)
target_sources(pushsim_control PRIVATE walking_params.cpp walking_gain_poses.cpp walking_controller.cpp)
