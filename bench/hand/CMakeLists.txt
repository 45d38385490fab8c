pushsim_add_bench(hand_bench SOURCES hand_bench.cpp LIBS pushsim_control)
