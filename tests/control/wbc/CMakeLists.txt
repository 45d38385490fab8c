pushsim_add_test(control_wbc_tests SOURCES id_qp_test.cpp joint_stop_bounds_test.cpp LIBS pushsim_control yaml-cpp)
# the 1 kHz solve allocates nothing; the counting allocator replaces the global allocation
# functions, so it is a program of its own
pushsim_add_test(control_wbc_no_allocation_tests
  SOURCES id_qp_alloc_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
  LIBS pushsim_control yaml-cpp)
