target_sources(pushsim_control PRIVATE
  actuation_params.cpp
  butterworth.cpp
  joint_sensing.cpp
  sine_fit.cpp
  torque_loop.cpp
  torque_loop_presets.cpp
  torque_loop_response.cpp
  torque_tracking.cpp)
