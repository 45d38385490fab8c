pushsim_add_test(integration_tests SOURCES headless_run_test.cpp dynamics_vs_bullet_test.cpp walking_run_test.cpp
  robots_run_test.cpp
  walking_mpc_run_test.cpp standing_pose_run_test.cpp
  LIBS pushsim_runner)
