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
  LIBS pushsim_control yaml-cpp)
