# Replays every input under tests/data/fuzz_regressions/ through the loader its fuzz target
# drives (fuzz/), with the normal compiler: no libFuzzer needed.
pushsim_add_test(fuzz_regression_tests SOURCES fuzz_regression_test.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/fuzz_inputs.cpp ${PROJECT_SOURCE_DIR}/fuzz/fuzz_workdir.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/load_scenario_input.cpp ${PROJECT_SOURCE_DIR}/fuzz/load_urdf_input.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/load_push_csv_input.cpp ${PROJECT_SOURCE_DIR}/fuzz/load_sweep_spec_input.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/load_robot_description_input.cpp
  LIBS pushsim_sweep)
