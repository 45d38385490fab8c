pushsim_add_test(qp_test
  SOURCES qp_problem_test.cpp qp_solver_test.cpp
  LIBS pushsim_control)

# separate executable: it replaces malloc to count heap allocations during solves
pushsim_add_test(qp_alloc_test
  SOURCES qp_solver_alloc_test.cpp malloc_counter.cpp
  LIBS pushsim_control)
