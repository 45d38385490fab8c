# Thesis Fig. 5.6's grid of plain runs (sweeps/fig5_6_grid.yaml: 12-30 N s on the chest, 0.1 s,
# nine gait times, three wall distances) with the hand held out to the wall while it is idle
# (hand_ready_gap 0.05 m off the nearest candidate it reaches, within hand_ready_reach's 0.5 m;
# 0: the arm at the side, as before) and sent by the trunk's tip (hand_tip_rate 0.5 1/s), either
# at any distance or only when a candidate is within 0.3 m of palm travel (hand_tip_reach).
# docs/hand.md sec. 16 has the figures. 1080 runs, about 16 min on 2 cores:
#   build/bin/pushsim sweep sweeps/fig5_6_ready.yaml --out out/fig56_ready --jobs 2
#   tools/fig56_grid_summary.py out/fig56_ready/results.csv
description: Thesis Fig. 5.6 as a grid of plain runs, the hand held out to the wall and sent by the trunk's tip
scenario: ../scenarios/wall_recovery_0step.yaml
set:
  duration: 12.3
  controller.hand_contact: "on"
  controller.hand_tip_rate: 0.5
outputs: [fell, fall_reason, walking.steps_landed, walking.steps_planned]
axes:
  - key: world.wall.position
    name: wall                   # its face at y = 0.60, 0.72 and 0.88 m: 0, 1 and 2 steps
    values: [[0.0, 0.65, 1.0], [0.0, 0.77, 1.0], [0.0, 0.93, 1.0]]
  - key: controller.hand_ready_gap
    values: [0, 0.05]
  - key: controller.hand_tip_reach
    values: [0, 0.3]
  - key: push.start
    range: {from: 5.4, to: 6.2, step: 0.1}
  - key: push.magnitude          # the impulse [N s] of the scenario's 0.1 s chest push
    range: {from: 12, to: 30, step: 2}
