pushsim_add_test(control_walking_wbc_tests
  SOURCES whole_body_ik_test.cpp feedforward_torque_test.cpp
  LIBS pushsim_control yaml-cpp)
