# Thesis Fig. 5.7 in our terms: a 10 N s push recovered while the hand is on the wall. The set-up
# of wall_recovery_0step.yaml (walking in place, the wall's face 0.60 m from the centre line, the
# soles 0.5 m from it, so no step can go towards the wall), pushed with the thesis' 10 N s at
# the same moment, 0.3 s after the double support that follows the fourth step. The walk holds
# 10 N s without the hand, and the slack of its own plan stays below the 1 cm that calls the hand;
# the slack of the MPC solved from the measured state (hand_slack_from: measured) passes it within
# 0.3 s, and the left hand goes to the wall. tools/hand_experiments.py --only fig57 plots the push, the hand's
# desired and measured force and the ZMP and CoM across the wall (docs/hand.md sec. 11).
description: Walking in place 0.60 m from the wall, pushed 10 N s towards it; the hand goes to the wall (thesis Fig. 5.7)
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall:
    position: [0.0, 0.65, 1.0]   # its face at y = 0.60 m
  contact_points:
    grid: {along: [-0.4, 0.4, 5], height: [0.7, 1.3, 4], friction: 0.8}
duration: 11.0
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
    start: 6.1
    profile: constant
    force: 100                   # [N] for 0.1 s: 10 N s
    duration: 0.1
controller:
  type: walking_lqr
  planner: mpc
  stabilizer: id_qp
  hand_contact: on
  hand_slack_from: measured      # the solve from the measured state sees the 10 N s; the walk's own plan does not
