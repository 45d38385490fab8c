pushsim_add_test(control_controller_tests
  SOURCES lqr_controller_test.cpp contact_wrench_guard_test.cpp support_switch_test.cpp
    one_foot_recovery_test.cpp pd_diag_test.cpp walking_controller_test.cpp
  LIBS pushsim_engine)

# full simulations through SimLoop (Bullet)
pushsim_add_test(control_controller_push_tests
  SOURCES lqr_push_recovery_test.cpp
  LIBS pushsim_runner)

# replaces the global allocation functions, so it is a program of its own
pushsim_add_test(control_controller_no_allocation_tests
  SOURCES controller_no_allocation_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
  LIBS pushsim_engine)

# walking_lqr through a recorded walk; a program of its own like the one above
pushsim_add_test(control_walking_controller_no_allocation_tests
  SOURCES walking_no_allocation_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
  LIBS pushsim_runner)
