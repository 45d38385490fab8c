# footstep plans, their checks, the gait timeline and the ZMP reference (walk-plan)
pushsim_add_test(control_walking_plan_tests
  SOURCES footstep_plan_test.cpp footstep_checks_test.cpp gait_def_test.cpp gait_timeline_test.cpp
    zmp_reference_test.cpp
  LIBS pushsim_control)
# the 1 kHz lookups and the preview window allocate nothing; the counting allocator replaces
# the global allocation functions, so it is a program of its own
pushsim_add_test(control_walking_plan_no_allocation_tests
  SOURCES plan_no_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
  LIBS pushsim_control)
