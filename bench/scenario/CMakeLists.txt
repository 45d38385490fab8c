pushsim_add_bench(scenario_bench SOURCES scenario_bench.cpp LIBS pushsim_engine)
target_compile_definitions(scenario_bench PRIVATE PUSHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
