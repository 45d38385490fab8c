target_sources(pushsim_engine PRIVATE atomic_file.cpp csv_writer.cpp output_path.cpp json_writer.cpp)
target_sources(pushsim_engine PRIVATE plot_png.cpp)
