# A fault the robot survives while walking: 10 kg appear on the chest (at its centre of mass)
# 4 s into a walk in place, 16 % of the robot's 62.5 kg, that the controller's model does not
# know of. The footstep MPC on the whole-body ID-QP lands all ten steps with it.
description: Walking in place, a 10 kg payload on the chest from 4 s (survived)
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [0.0, 0.65, 1.0]   # its face at y = 0.6 m
duration: 15.0
gait:
  pattern: in_place
  steps: 10
  single_support: 1.0
  double_support: 0.1
  start: 0.5
faults:
  - name: backpack
    type: payload
    link: chest
    mass: 10                     # [kg]
    start: 4.0                   # [s], to the end
controller:
  type: walking_lqr
  planner: mpc
  stabilizer: id_qp
