pushsim_add_bench(hand_bench SOURCES hand_bench.cpp LIBS pushsim_control)
pushsim_add_bench(reach_bench SOURCES reach_bench.cpp LIBS pushsim_runner)
target_compile_definitions(reach_bench PRIVATE PUSHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
