# Walking in place beside the wall under the footstep MPC (thesis sec. 5.3.1) and the whole-body
# ID-QP (sec. 5.4.2), pushed backward 24 N s 40 % into the third left single support. The MPC
# moves the swinging foot and the next ones back, inside their reach and 0.35 m from the wall,
# and the walk goes on with the stance feet sliding 2 cm at most; on its fixed footsteps
# (planner: preview) the same walk slides its stance foot 6 cm, and at 28 N s it falls where the
# MPC walk does not (docs/mpc.md).
description: Walking in place with the footstep MPC, pushed backward 24 N s; it steps back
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
  - name: backward
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [-1.0, 0.0, 0.0]
    start: {phase: left_single_support, fraction: 0.4, step: 3}
    profile: constant
    force: 240                   # [N], 24 N s
    duration: 0.1
controller:
  type: walking_lqr
  planner: mpc
  stabilizer: id_qp
