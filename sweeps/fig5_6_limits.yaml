# Fig. 5.6's grid of plain runs (sweeps/fig5_6_grid.yaml) with the ID-QP's joint stops as a
# setting: idqp_limit_braking 0 (the stops left to Bullet), 20 and 100 rad/s^2, the hand off
# and on (docs/hand.md sec. 15). 1620 runs, about 25 min on 2 cores.
#   build/bin/pushsim sweep sweeps/fig5_6_limits.yaml --out out/fig56_limits --jobs 2
#   tools/fig56_grid_summary.py out/fig56_limits/results.csv
description: Thesis Fig. 5.6 as a grid of plain runs, with and without the ID-QP's joint stops
scenario: ../scenarios/wall_recovery_0step.yaml
set:
  duration: 12.3
outputs: [fell, fall_reason, walking.steps_landed, walking.steps_planned]
axes:
  - key: world.wall.position
    name: wall                   # its face at y = 0.60, 0.72 and 0.88 m: 0, 1 and 2 steps
    values: [[0.0, 0.65, 1.0], [0.0, 0.77, 1.0], [0.0, 0.93, 1.0]]
  - key: controller.idqp_limit_braking
    values: [0, 20, 100]
  - key: controller.hand_contact
    name: hand
    values: ["off", "on"]
  - key: push.start
    range: {from: 5.4, to: 6.2, step: 0.1}
  - key: push.magnitude          # the impulse [N s] of the scenario's 0.1 s chest push
    range: {from: 12, to: 30, step: 2}
