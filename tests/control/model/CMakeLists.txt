pushsim_add_test(control_model_tests
  SOURCES
    so3_test.cpp
    configuration_test.cpp
    spatial_test.cpp
    data_test.cpp
    kinematics_test.cpp
    dynamics_test.cpp
    mass_factorization_test.cpp
    momentum_test.cpp
    contact_test.cpp
    gravity_compensation_test.cpp
    weight_shift_posture_test.cpp
    standing_posture_test.cpp
  LIBS pushsim_control yaml-cpp)

# replaces the global allocation functions, so it is a program of its own
pushsim_add_test(control_model_no_allocation_tests
  SOURCES no_allocation_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
  LIBS pushsim_control)
