target_sources(pushsim_control PRIVATE cart_table.cpp zmp_preview.cpp)
