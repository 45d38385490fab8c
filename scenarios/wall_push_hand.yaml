# Walking in place beside the wall under the footstep MPC and the whole-body ID-QP, pushed
# 28 N s towards the wall 40 % into the third left single support. The MPC asks for ZMP slack,
# the left hand goes to the point the contact selection picks among those it reaches (the
# green spheres; the chosen one is orange), touches the wall, pushes with QP1's force for the
# slack and lets go, and the walk goes on. The soles keep 0.5 m from the wall's face: at the
# thesis' 0.35 m this robot's forearm brushes the wall after the step towards it, with or
# without the hand. docs/hand.md sec. 10 has what the hand adds (tools/hand_experiments.py).
description: Walking beside the wall, pushed 28 N s towards it; the hand catches the wall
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
  wall_clearance: 0.5
pushes:
  - name: towards_the_wall
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [0.0, 1.0, 0.0]
    start: {phase: left_single_support, fraction: 0.4, step: 3}
    profile: constant
    force: 280                   # [N], 28 N s
    duration: 0.1
controller:
  type: walking_lqr
  planner: mpc
  stabilizer: id_qp
  hand_contact: on
