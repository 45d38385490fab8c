# Walking forward 1.6 m beside the wall (thesis Fig. 4.5 layout): fourteen footprints
# 0.123 m apart at the ch. 5 timing (1.0 s single support, 0.1 s double support), the left
# sole 0.5 m from the wall's face all the way. docs/walking.md plots the desired against the
# measured CoP; steps of 0.15 m and more straighten the trailing knee early in the swing.
description: Walking forward 1.6 m beside the wall
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [1.0, 0.65, 1.0]   # its face at y = 0.6 m, from x = -1.5 to 3.5 m
    size: [5.0, 0.1, 2.0]
  contact_points:
    grid: {along: [-0.6, 2.2, 8], height: [0.7, 1.3, 4], friction: 0.8}
duration: 20.0
gait:
  pattern: forward
  distance: 1.6
  step_length: 0.125
  single_support: 1.0
  double_support: 0.1
  start: 0.5
controller:
  type: walking_lqr
