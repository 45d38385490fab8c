# Walking in place beside the wall (thesis Fig. 4.4 stack, ch. 5 timing: 1.0 s single support,
# 0.1 s double support): the gait plan's ZMP reference, the CoM from preview control, the
# whole-body reference by IK with its feed-forward torque, and the LQR gain set of the
# estimated contact state (docs/walking.md).
description: Walking in place, 10 steps, beside the wall
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [0.0, 0.65, 1.0]   # its face at y = 0.6 m, 0.5 m from the left sole
  contact_points:
    grid: {along: [-0.4, 0.4, 5], height: [0.7, 1.3, 4], friction: 0.8}
duration: 15.0
gait:
  pattern: in_place
  steps: 10
  single_support: 1.0
  double_support: 0.1
  start: 0.5
controller:
  type: walking_lqr
