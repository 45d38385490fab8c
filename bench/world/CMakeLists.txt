pushsim_add_bench(world_bench SOURCES world_bench.cpp LIBS pushsim_runner)
