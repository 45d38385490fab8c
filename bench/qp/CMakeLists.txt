pushsim_add_bench(qp_bench SOURCES qp_bench.cpp LIBS pushsim_control)
