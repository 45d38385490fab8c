# pushsim-gui: the interactive app. Optional: PUSHSIM_BUILD_GUI is on by default when GLFW
# (glfw3) and Dear ImGui (imgui, Debian's libimgui-dev with its glfw and opengl3 backends)
# are found through pkg-config. The headless `pushsim` and pushsim_runner/pushsim_engine
# never link either.
pkg_check_modules(GLFW3 QUIET IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(GLFW3_FOUND AND IMGUI_FOUND)
  set(pushsim_gui_default ON)
else()
  set(pushsim_gui_default OFF)
endif()
option(PUSHSIM_BUILD_GUI "Build pushsim-gui (needs GLFW and Dear ImGui)" ${pushsim_gui_default})
if(NOT PUSHSIM_BUILD_GUI)
  message(STATUS "pushsim-gui: not built (PUSHSIM_BUILD_GUI=OFF; glfw3 found: ${GLFW3_FOUND}, "
                 "imgui found: ${IMGUI_FOUND})")
  return()
endif()
if(NOT (GLFW3_FOUND AND IMGUI_FOUND))
  message(FATAL_ERROR "PUSHSIM_BUILD_GUI=ON needs pkg-config modules glfw3 and imgui "
                      "(Debian: libglfw3-dev libimgui-dev)")
endif()

# the session, physics thread and the GUI's geometry: no ImGui, no GLFW (tested headless)
add_library(pushsim_gui_core STATIC
  decision_status.cpp
  gait_edit.cpp
  gain_matrix.cpp
  gui_script.cpp
  number_format.cpp
  param_tuner.cpp
  physics_thread.cpp
  picking.cpp
  plot_history.cpp
  plot_signals.cpp
  push_gesture.cpp
  session_timeline.cpp
  sim_session.cpp
  view_camera.cpp
  window_fit.cpp)
target_include_directories(pushsim_gui_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pushsim_gui_core PUBLIC pushsim_runner pushsim_options Threads::Threads)

# ImGui widgets, panels, scripted input and the window
add_library(pushsim_gui_app STATIC
  gui_app.cpp
  gui_panels.cpp
  heatmap_widget.cpp
  imgui_util.cpp
  param_panel.cpp
  plot_widget.cpp
  script_runner.cpp)
target_include_directories(pushsim_gui_app PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(pushsim_gui_app SYSTEM PUBLIC ${IMGUI_INCLUDE_DIRS}
                           ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(pushsim_gui_app
  PUBLIC pushsim_gui_core PkgConfig::IMGUI PkgConfig::GLFW3 PkgConfig::OPENGL ${CMAKE_DL_LIBS})

add_executable(pushsim-gui main.cpp)
target_link_libraries(pushsim-gui PRIVATE pushsim_gui_app CLI11::CLI11)
set_target_properties(pushsim-gui PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
