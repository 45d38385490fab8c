# Walking forward 1.6 m beside the wall (thesis Fig. 4.5 layout): nine 0.2 m footprints at the
# ch. 5 timing (1.0 s single support, 0.1 s double support), the left sole 0.5 m from the
# wall's face all the way. docs/walking.md plots the desired against the measured CoP.
description: Walking forward 1.6 m beside the wall
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [1.0, 0.65, 1.0]   # its face at y = 0.6 m, from x = -1.5 to 3.5 m
    size: [5.0, 0.1, 2.0]
  contact_points:
    grid: {along: [-1.0, 1.0, 9], height: [0.7, 1.3, 4], friction: 0.8}
duration: 15.0
gait:
  pattern: forward
  distance: 1.6
  step_length: 0.2
  single_support: 1.0
  double_support: 0.1
  start: 0.5
controller:
  type: walking_lqr
