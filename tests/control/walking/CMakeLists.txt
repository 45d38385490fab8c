pushsim_add_test(control_walking_wbc_tests
  SOURCES whole_body_ik_test.cpp feedforward_torque_test.cpp
  LIBS pushsim_control yaml-cpp)
pushsim_add_test(control_walking_swing_tests SOURCES swing_trajectory_test.cpp contact_estimator_test.cpp LIBS pushsim_control)
# replaces the global allocation functions, so it is a program of its own
pushsim_add_test(control_walking_swing_no_allocation_tests SOURCES swing_no_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp LIBS pushsim_control)
