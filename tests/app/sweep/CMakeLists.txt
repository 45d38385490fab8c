pushsim_add_test(sweep_tests SOURCES key_path_test.cpp sweep_spec_test.cpp sweep_cases_test.cpp
  sweep_output_test.cpp sweep_plots_test.cpp LIBS pushsim_sweep)
