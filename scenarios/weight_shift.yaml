# Thesis Table 4.1's side-to-side ZMP without contact switching: both feet stay on the ground
# while the ZMP reference rests 4 s over one sole and moves to the other in 4 s (the
# "single support" of the timeline, lift: false, holds the weight on one foot). The gain set
# in use is the double-support design at the nearest of poses_per_contact CoM positions
# (1, 3 or 5; docs/walking.md compares them).
description: Side-to-side weight shifts, SSP 4 s / DSP 4 s, feet down
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [0.0, 0.65, 1.0]
duration: 30.0
gait:
  pattern: in_place
  lift: false
  steps: 3
  single_support: 4.0
  double_support: 4.0
  initial_double_support: 4.0
  final_double_support: 4.0
  start: 0.5
controller:
  type: walking_lqr
  poses_per_contact: 3
