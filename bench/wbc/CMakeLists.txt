pushsim_add_bench(wbc_bench SOURCES wbc_bench.cpp LIBS pushsim_control yaml-cpp)
