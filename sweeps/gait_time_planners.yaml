# Thesis Fig. 5.6's layout on the walk in place beside the wall: the largest impulse towards
# the wall recovered at each time of the gait, one curve per variant of the walking
# controller (the ZMP preview on fixed footsteps, the footstep MPC). The times run through
# one gait cycle from the third left single support (the foot beside the wall carries the
# robot) to the next; push_start in results.csv is the time each phase resolved to.
#   build/bin/pushsim sweep sweeps/gait_time_planners.yaml --out out/gait_time --jobs 2
#   build/bin/pushsim sweep-plot out/gait_time/results.csv --out out/gait_time \
#     --group controller.planner --versus push_start
description: Largest impulse towards the wall over the gait, preview vs MPC planner
scenario: ../scenarios/walk_push_in_place.yaml
kind: max_impulse
push:
  link: chest
  point: [0.0, 0.0, 0.2]
  direction: [0.0, 1.0, 0.0]     # towards the wall
  start: 1.0                     # replaced by the start axis
  duration: 0.1
search:
  max_impulse: 30
  tolerance: 1.0
  settle: 2.0
axes:
  - key: controller.planner
    values: [preview, mpc]
  - key: push.start
    values:
      - {phase: left_single_support, step: 3, fraction: 0.1}
      - {phase: left_single_support, step: 3, fraction: 0.3}
      - {phase: left_single_support, step: 3, fraction: 0.5}
      - {phase: left_single_support, step: 3, fraction: 0.7}
      - {phase: left_single_support, step: 3, fraction: 0.9}
      - {phase: double_support, step: 7, fraction: 0.5}
      - {phase: right_single_support, step: 4, fraction: 0.1}
      - {phase: right_single_support, step: 4, fraction: 0.3}
      - {phase: right_single_support, step: 4, fraction: 0.5}
      - {phase: right_single_support, step: 4, fraction: 0.7}
      - {phase: right_single_support, step: 4, fraction: 0.9}
