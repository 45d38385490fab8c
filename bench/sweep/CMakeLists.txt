pushsim_add_bench(sweep_bench SOURCES sweep_bench.cpp LIBS pushsim_sweep)
