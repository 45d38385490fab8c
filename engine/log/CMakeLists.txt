target_sources(pushsim_engine PRIVATE atomic_file.cpp)
