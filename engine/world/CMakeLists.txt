target_sources(pushsim_engine PRIVATE physics_world.cpp contact_summary.cpp push.cpp random_pushes.cpp fault.cpp)
