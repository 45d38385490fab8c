# The walk at 0.5 m/s beside the wall (scenarios/wall_recovery_walking.yaml) pushed for 0.2 s
# on the chest towards the wall: every force from 60 to 240 N (12-48 N s) in three directions
# (90 deg: along +y, straight at the wall; 45 and 135 deg: towards it and ahead or behind), at
# four times of a stride, with no hand and with the hand deciding on all of its slack (any) or
# on the part along the wall's normal (wall). Plain runs, not searches: the outcomes are not
# monotonic in the force (docs/hand.md sec. 13), so the share recovered over the grid says more
# than the largest force below the first failure. 336 runs (the hand off twice: the slack axis
# must not matter then), about 10 min on 2 cores.
#   build/bin/pushsim sweep sweeps/brace_walking.yaml --out out/brace --jobs 2
description: 0.2 s pushes towards the wall while walking at 0.5 m/s, no hand and two hand triggers
scenario: ../scenarios/wall_recovery_walking.yaml
outputs: [fell, walking.steps_landed, walking.steps_planned, max_wall_force]
axes:
  - key: controller.hand_contact
    name: hand
    values: ["off", "on"]
  - key: controller.hand_slack_axis
    values: ["any", "wall"]
  - key: push.direction
    values: [90, 45, 135]
  - key: push.magnitude           # the impulse [N s]: 60 to 240 N for 0.2 s
    range: {from: 12, to: 48, step: 6}
  - key: push.start
    values: [4.5, 4.75, 5.0, 5.25]
