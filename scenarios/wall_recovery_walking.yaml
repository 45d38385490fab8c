# Walking forward at 0.5 m/s beside the wall (0.25 m steps, 0.4 s single and 0.1 s double
# supports) on the lower walk_low posture (CoM 0.77 m, knees 0.55 rad; on stand_centered, 0.78 m,
# the walk falls within two steps at 0.25 m/s and faster), pushed for 0.2 s
# towards the wall: 120 N, where a 2025 study of bracing against walls while walking took
# 100 N. The left palm touches the wall at 5.6 s, QP1 asks up to 33 N of it, the hand lets go at
# 6.3 s and the walk lands all 15 steps; with hand_contact: off it falls at 6.2 s.
# hand_slack_axis: wall sends the hand only for the part of the MPC's slack that a push on the
# wall can give: walking this fast, the slack of the plain gait points ahead of the sole, and
# a reach for it swung the arm and held the palm on a wall the body walks past. docs/hand.md
# sec. 13 measures every direction, speed and wall (tools/hand_experiments.py --only brace).
description: Walking forward at 0.5 m/s beside the wall, pushed 0.2 s towards it
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: walk_low
world:
  wall:
    position: [1.5, 0.65, 1.0]   # its face at y = 0.60 m, from x = -2.5 to 5.5 m
    size: [8.0, 0.1, 2.0]
  contact_points:
    grid: {along: [-1.5, 3.5, 11], height: [0.7, 1.3, 4], friction: 0.8}
duration: 12.0
gait:
  pattern: forward
  distance: 3.5
  step_length: 0.25
  single_support: 0.4
  double_support: 0.1
  start: 0.5
  wall_clearance: 0.5
pushes:
  - name: towards_the_wall
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [0.0, 1.0, 0.0]
    start: 4.75                  # halfway through the 7th step's single support
    profile: constant
    force: 120                   # [N] for 0.2 s: 24 N s
    duration: 0.2
controller:
  type: walking_lqr
  planner: mpc
  stabilizer: id_qp
  hand_contact: on
  hand_slack_axis: wall
