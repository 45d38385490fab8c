# pushsim-gui's logic (no window) and, under Xvfb, the app itself
if(NOT TARGET pushsim_gui_app)
  return()
endif()
pushsim_add_test(gui_tests PREFIX gui/
  SOURCES gui_script_test.cpp param_panel_test.cpp param_tuner_test.cpp physics_thread_test.cpp
          picking_test.cpp plot_history_test.cpp push_gesture_test.cpp sim_session_test.cpp
          view_camera_test.cpp number_format_test.cpp window_fit_test.cpp plot_widget_test.cpp
          gui_panels_test.cpp gain_matrix_test.cpp gait_edit_test.cpp decision_status_test.cpp
          script_runner_test.cpp session_timeline_test.cpp
  LIBS pushsim_gui_app)

# the app under Xvfb (skips with a message when xvfb-run is missing)
pushsim_add_test(gui_smoke_tests SERIAL PREFIX gui/ SOURCES gui_smoke_test.cpp LIBS pushsim_gui_core PkgConfig::STB)
target_compile_definitions(gui_smoke_tests PRIVATE PUSHSIM_GUI_BINARY="$<TARGET_FILE:pushsim-gui>")
add_dependencies(gui_smoke_tests pushsim-gui)
