pushsim_add_bench(model_bench SOURCES model_bench.cpp LIBS pushsim_control)
