# pushsim_runner: the SimLoop shared by the CLI and the GUI.
add_library(pushsim_runner STATIC sim_loop.cpp tick_log.cpp headless_run.cpp run_summary.cpp walking_metrics.cpp
  max_push_search.cpp interrupt.cpp fault_injector.cpp output_budget.cpp
  scene_builder.cpp frame_recorder.cpp contact_reach.cpp)
target_include_directories(pushsim_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pushsim_runner PUBLIC pushsim_engine pushsim_options)
