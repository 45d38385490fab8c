# the `pushsim` headless command line; it never links ImGui or GLFW
add_library(pushsim_cli STATIC command_list.cpp run_command.cpp screenshot_command.cpp
  video_options.cpp torque_tracking_command.cpp
  bench_hand_command.cpp maxpush_command.cpp gains_command.cpp plot_command.cpp pose_command.cpp
  sweep_command.cpp sweep_merge_command.cpp sweep_plot_command.cpp)
target_include_directories(pushsim_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pushsim_cli PUBLIC pushsim_runner pushsim_sweep CLI11::CLI11 pushsim_options)

add_executable(pushsim main.cpp)
target_link_libraries(pushsim PRIVATE pushsim_cli)
set_target_properties(pushsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
