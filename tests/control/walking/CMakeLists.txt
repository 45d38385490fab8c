pushsim_add_test(control_walking_swing_tests SOURCES swing_trajectory_test.cpp contact_estimator_test.cpp LIBS pushsim_control)
# replaces the global allocation functions, so it is a program of its own
pushsim_add_test(control_walking_swing_no_allocation_tests SOURCES swing_no_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp LIBS pushsim_control)
