pushsim_add_test(scenario_tests SOURCES scenario_loader_test.cpp scenario_writer_test.cpp gait_section_test.cpp
  scenario_tree_test.cpp LIBS pushsim_engine)
