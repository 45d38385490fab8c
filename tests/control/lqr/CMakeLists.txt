pushsim_add_test(control_lqr_tests
  SOURCES care_test.cpp dare_test.cpp contact_linearization_test.cpp lqr_cost_test.cpp
    lqr_design_test.cpp rank_deficient_contacts_test.cpp sampled_closed_loop_test.cpp
  LIBS pushsim_control)
