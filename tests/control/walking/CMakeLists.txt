pushsim_add_test(control_walking_tests
  SOURCES footstep_plan_test.cpp footstep_checks_test.cpp gait_def_test.cpp gait_timeline_test.cpp
    zmp_reference_test.cpp cart_table_test.cpp zmp_preview_test.cpp swing_trajectory_test.cpp
    contact_estimator_test.cpp whole_body_ik_test.cpp sole_wrench_test.cpp feedforward_torque_test.cpp
    walking_phase_test.cpp footstep_mpc_test.cpp footstep_mpc_standing_test.cpp
    walking_mpc_planner_test.cpp swing_retarget_test.cpp step_timing_test.cpp
  LIBS pushsim_control yaml-cpp)
# the 1 kHz lookups, the preview window and step, the swing reference and the contact update
# allocate nothing; the counting allocator replaces the global allocation functions, so it
# is a program of its own
pushsim_add_test(control_walking_no_allocation_tests
  SOURCES plan_no_allocation_test.cpp zmp_preview_alloc_test.cpp swing_no_allocation_test.cpp
    footstep_mpc_no_allocation_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
  LIBS pushsim_control)
# replanning a walk in progress
pushsim_add_test(control_walking_replan_tests SOURCES footstep_replan_test.cpp LIBS pushsim_control)
