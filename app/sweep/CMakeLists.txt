# pushsim_sweep: sweep specs, their cases, running and merging them (the CLI's sweep commands)
add_library(pushsim_sweep STATIC key_path.cpp sweep_spec.cpp sweep_cases.cpp sweep_case_run.cpp
  sweep_output.cpp sweep_run.cpp sweep_merge.cpp results_table.cpp sweep_plots.cpp)
target_include_directories(pushsim_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pushsim_sweep PUBLIC pushsim_runner pushsim_options)
