# Walking in place beside the wall under the footstep MPC and the whole-body ID-QP, pushed
# 28 N s towards the wall 40 % into the third left single support. The steps alone cannot
# take it: the MPC asks for ZMP slack, the left hand reaches the nearest contact point it can
# reach (the green spheres; the chosen one is orange), touches the wall and lets go, and the
# walk goes on. With hand_contact: off the left forearm hits the wall and the run is a fall
# (fall.wall_contact). docs/hand.md sec. 9 has the figures: 23.3 N s without the hand, 31.1
# with it (maxpush --dir y --scan 10).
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
