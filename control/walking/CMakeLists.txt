# footstep plans, their checks, the gait timeline and the ZMP reference (walk-plan)
target_sources(pushsim_control PRIVATE
  footstep_plan.cpp footstep_checks.cpp gait_def.cpp gait_timeline.cpp zmp_reference.cpp)
