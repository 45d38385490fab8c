target_sources(pushsim_control PRIVATE
  qp_problem.cpp
  qp_solver.cpp)
