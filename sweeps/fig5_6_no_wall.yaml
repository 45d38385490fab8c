# Is the wall what limits Fig. 5.6's walk? The grid of sweeps/fig5_6_grid.yaml (12-30 N s on the
# chest, 0.1 s, nine gait times), the hand off, with the wall at the 0-step distance (its face at
# y = 0.60 m) and 4.35 m further away (4.95 m: no step, no arm and no fall reaches it), side by side.
# docs/hand.md sec. 16. 180 runs, about 3 min on 2 cores:
#   build/bin/pushsim sweep sweeps/fig5_6_no_wall.yaml --out out/fig56_no_wall --jobs 2
#   tools/fig56_grid_summary.py out/fig56_no_wall/results.csv
description: Thesis Fig. 5.6's walk without the hand, the wall beside it and far away
scenario: ../scenarios/wall_recovery_0step.yaml
set:
  duration: 12.3
  controller.hand_contact: "off"
outputs: [fell, fall_reason, walking.steps_landed, walking.steps_planned]
axes:
  - key: world.wall.position
    name: wall
    values: [[0.0, 0.65, 1.0], [0.0, 5.0, 1.0]]
  - key: push.start
    range: {from: 5.4, to: 6.2, step: 0.1}
  - key: push.magnitude          # the impulse [N s] of the scenario's 0.1 s chest push
    range: {from: 12, to: 30, step: 2}
