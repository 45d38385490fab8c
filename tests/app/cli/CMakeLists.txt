pushsim_add_test(cli_tests SOURCES cli_test.cpp LIBS)
target_compile_definitions(cli_tests PRIVATE PUSHSIM_BINARY="$<TARGET_FILE:pushsim>")
add_dependencies(cli_tests pushsim)
