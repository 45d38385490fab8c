# Thesis Fig. 5.6's pushes as plain runs: every impulse from 12 to 30 N s (steps of 2) towards
# the wall on the chest (0.1 s), at the nine gait times of sweeps/fig5_6.yaml (5.4-6.2 s), the
# three wall distances (0, 1, 2 recovery steps), with the hand off and on, and with the hand's
# trigger on the trunk's tip (hand_tip_rate 0.5 1/s) or on the MPC's slack alone (0). The
# outcome is not monotonic in the impulse (docs/hand.md sec. 14: at 0 steps, 5.7 s, the walk
# without the hand falls at 18 and 20 N s and recovers 22), so a bisection's largest impulse
# is noisy; the share of the grid recovered, and the first failure from below, are the figures.
# A run is recovered when it does not fall and lands all 8 steps, as maxpush judges a walk (the
# duration is maxpush's: the plan's end plus 2 s). 1080 runs (the hand off twice: the trigger
# must not matter then), about 17 min on 2 cores.
#   build/bin/pushsim sweep sweeps/fig5_6_grid.yaml --out out/fig56_grid --jobs 2
description: Thesis Fig. 5.6 as a grid of plain runs, the hand off, on, and on with the tip trigger
scenario: ../scenarios/wall_recovery_0step.yaml
set:
  duration: 12.3
outputs: [fell, fall_reason, walking.steps_landed, walking.steps_planned]
axes:
  - key: world.wall.position
    name: wall                   # its face at y = 0.60, 0.72 and 0.88 m: 0, 1 and 2 steps
    values: [[0.0, 0.65, 1.0], [0.0, 0.77, 1.0], [0.0, 0.93, 1.0]]
  - key: controller.hand_tip_rate
    values: [0, 0.5]
  - key: controller.hand_contact
    name: hand
    values: ["off", "on"]
  - key: push.start
    range: {from: 5.4, to: 6.2, step: 0.1}
  - key: push.magnitude          # the impulse [N s] of the scenario's 0.1 s chest push
    range: {from: 12, to: 30, step: 2}
