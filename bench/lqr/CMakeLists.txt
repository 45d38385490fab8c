pushsim_add_bench(lqr_bench SOURCES lqr_bench.cpp LIBS pushsim_runner)
