# Walking in place beside the wall at the thesis ch. 5 timing and pushed towards the wall 40 %
# into the third left single support (the foot beside the wall carries the robot): the
# experiment of thesis Fig. 5.6 without stepping or a hand. docs/walking.md gives the largest
# impulse recovered at each time of the gait.
description: Walking in place, pushed towards the wall in the third left single support
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [0.0, 0.65, 1.0]   # its face at y = 0.6 m
  contact_points:
    grid: {along: [-0.4, 0.4, 5], height: [0.7, 1.3, 4], friction: 0.8}
duration: 12.0
gait:
  pattern: in_place
  steps: 8
  single_support: 1.0
  double_support: 0.1
  start: 0.5
pushes:
  - name: towards_the_wall
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [0.0, 1.0, 0.0]
    start: {phase: left_single_support, fraction: 0.4, step: 3}
    profile: constant
    force: 40                    # [N], 4 N s
    duration: 0.1
controller:
  type: walking_lqr
