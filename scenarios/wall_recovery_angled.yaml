# Walking in place beside a wall at 30 degrees to the walking direction (its face 0.60 m from
# the robot's centre, the wall-side sole 0.51 m from it), at the timing of
# wall_recovery_walking.yaml (0.4 s single, 0.1 s double supports, the walk_low posture),
# pushed for 0.2 s along +y, 30 degrees off the wall's normal. The candidates lie on the angled
# face, so the reach check, the contact selection and QP1 see its normal. 130 N at 4.5 s: the
# hand sets off, and turns back before it touches (the steps caught the push); the walk lands
# all 14 steps, as it does with hand_contact: off; at 140 N both fall. At this wall the hand adds
# nothing in any direction measured (docs/hand.md sec. 13, tools/hand_experiments.py --only brace).
description: Walking in place beside a wall at 30 degrees, pushed 0.2 s towards it
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: walk_low
world:
  wall:
    position: [-0.325, 0.5629, 1.0]   # 0.65 m from the origin along the wall's normal
    yaw: 0.5236                       # [rad] 30 degrees
    size: [4.0, 0.1, 2.0]
  contact_points:
    grid: {along: [-0.6, 0.6, 7], height: [0.7, 1.3, 4], friction: 0.8}
duration: 11.0
gait:
  pattern: in_place
  steps: 14
  single_support: 0.4
  double_support: 0.1
  start: 0.5
  wall_clearance: 0.5
pushes:
  - name: towards_the_wall
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [0.0, 1.0, 0.0]
    start: 4.5
    profile: constant
    force: 130                   # [N] for 0.2 s: 26 N s
    duration: 0.2
controller:
  type: walking_lqr
  planner: mpc
  stabilizer: id_qp
  hand_contact: on
  hand_slack_axis: wall
