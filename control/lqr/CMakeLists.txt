target_sources(pushsim_control PRIVATE
  lyapunov.cpp controllability.cpp care.cpp dare.cpp
  contact_linearization.cpp lqr_cost.cpp lqr_design.cpp lqr_law.cpp sampled_closed_loop.cpp)
