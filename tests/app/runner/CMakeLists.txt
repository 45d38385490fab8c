pushsim_add_test(runner_tests SOURCES sim_loop_test.cpp walking_metrics_test.cpp fault_injector_test.cpp output_budget_test.cpp
  contact_reach_test.cpp
  LIBS pushsim_runner)
# walks changed while they go on (walking_lqr, a few seconds of simulation each)
pushsim_add_test(runner_gait_tests SOURCES sim_loop_gait_test.cpp LIBS pushsim_runner)
