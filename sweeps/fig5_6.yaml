# Thesis Fig. 5.6 (sec. 5.4.2): the largest impulse towards the wall that the walk in place
# recovers, at the wall's three distances (0, 1 and 2 recovery steps before the feet meet the
# clearance), nine times from -0.4 to +0.4 s around the start of the double support that
# follows the fourth step (5.8 s), with the hand off and on: 54 maxpush searches. The
# scenarios/wall_recovery_{0,1,2}step.yaml differ only in the wall's position and their push;
# the push here replaces theirs. tools/hand_experiments.py --only fig56 runs the same searches
# one maxpush at a time, with its tables and plots (docs/hand.md sec. 10-11).
#   build/bin/pushsim sweep sweeps/fig5_6.yaml --out out/fig5_6 --jobs 2
#   build/bin/pushsim sweep-plot out/fig5_6/results.csv --out out/fig5_6 \
#     --group controller.hand_contact --versus push_start
description: Thesis Fig. 5.6, three wall distances x nine gait times, the hand off and on
scenario: ../scenarios/wall_recovery_0step.yaml
kind: max_impulse
push:
  link: chest
  point: [0.0, 0.0, 0.2]
  direction: [0.0, 1.0, 0.0]     # towards the wall
  start: 5.8                     # replaced by the start axis
  duration: 0.1
search:
  max_impulse: 50
  tolerance: 1.0
  scan: 4
  settle: 2.0
axes:
  - key: world.wall.position
    name: wall                   # its face at y = 0.60, 0.72 and 0.88 m: 0, 1 and 2 steps
    values: [[0.0, 0.65, 1.0], [0.0, 0.77, 1.0], [0.0, 0.93, 1.0]]
  - key: controller.hand_contact
    values: ["off", "on"]
  - key: push.start
    range: {from: 5.4, to: 6.2, step: 0.1}
