pushsim_add_test(actuator_tests
  SOURCES
    actuation_params_test.cpp
    butterworth_test.cpp
    gaussian_noise_test.cpp
    joint_sensing_test.cpp
    sine_fit_test.cpp
    torque_loop_test.cpp
    torque_loop_presets_test.cpp
    torque_loop_response_test.cpp
    torque_tracking_test.cpp
  LIBS pushsim_control)

# the loops on the shipped humanoid's joints
pushsim_add_test(actuator_humanoid_tests
  SOURCES humanoid_torque_loop_test.cpp
  LIBS pushsim_control)

# its own executable: malloc_counter.cpp replaces malloc for the whole program
pushsim_add_test(actuator_alloc_tests
  SOURCES
    torque_loop_alloc_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/control/qp/malloc_counter.cpp
  LIBS pushsim_control)
