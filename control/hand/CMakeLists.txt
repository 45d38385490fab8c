target_sources(pushsim_control PRIVATE
  hand_types.cpp
  arm_reach.cpp
  hand_phase.cpp
  zmp_shift.cpp
  wall_slack.cpp
  trunk_tip.cpp
  friction_pyramid.cpp
  force_qp1.cpp
  force_qp2.cpp
  force_qp2_exact.cpp
  contact_selection.cpp
  hand_benchmark.cpp)
# the benchmark runs on std::thread
target_link_libraries(pushsim_control PUBLIC Threads::Threads)
