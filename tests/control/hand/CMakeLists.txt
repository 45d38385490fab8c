pushsim_add_test(hand_test
  SOURCES
    hand_types_test.cpp
    zmp_shift_test.cpp
    wall_slack_test.cpp
    trunk_tip_test.cpp
    friction_pyramid_test.cpp
    force_qp1_test.cpp
    mccormick_test.cpp
    force_qp2_test.cpp
    force_qp2_exact_test.cpp
    contact_selection_test.cpp
    arm_reach_test.cpp
    hand_phase_test.cpp
    hand_benchmark_test.cpp
  LIBS pushsim_control yaml-cpp)

# separate executable: it replaces malloc to count heap allocations
pushsim_add_test(hand_alloc_test
  SOURCES hand_alloc_test.cpp ${PROJECT_SOURCE_DIR}/tests/control/qp/malloc_counter.cpp
  LIBS pushsim_control)
