pushsim_add_test(runner_tests SOURCES sim_loop_test.cpp LIBS pushsim_runner)
