# Turning on the spot beside the wall: eight steps of 0.15 rad each, the stance turns
# 0.6 rad (34 deg) to the left, at the ch. 5 timing (1.0 s single, 0.1 s double support).
description: Turning 0.6 rad on the spot beside the wall
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [0.0, 0.65, 1.0]   # its face at y = 0.6 m
  contact_points:
    grid: {along: [-0.4, 0.4, 5], height: [0.7, 1.3, 4], friction: 0.8}
duration: 13.0
gait:
  pattern: turn_left
  steps: 8
  turn: 0.15
  single_support: 1.0
  double_support: 0.1
  start: 0.5
controller:
  type: walking_lqr
