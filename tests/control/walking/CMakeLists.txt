pushsim_add_test(control_walking_preview_tests
  SOURCES cart_table_test.cpp zmp_preview_test.cpp
  LIBS pushsim_control)

# replaces the global allocation functions, so it is a program of its own
pushsim_add_test(control_walking_preview_alloc_tests
  SOURCES zmp_preview_alloc_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
  LIBS pushsim_control)
