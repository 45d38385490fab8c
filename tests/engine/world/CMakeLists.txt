pushsim_add_test(world_tests SOURCES physics_world_test.cpp push_test.cpp random_pushes_test.cpp LIBS pushsim_engine)
