pushsim_add_test(engine_log_tests
  SOURCES
    plot_png_test.cpp json_writer_test.cpp output_path_test.cpp
  LIBS pushsim_engine)
