# Thesis sec. 5.4.2 / Fig. 5.6, "0-step recovery": walking in place beside the wall under the
# footstep MPC and the whole-body ID-QP with the hand on, the wall's face at y = 0.60 m. The
# soles keep wall_clearance 0.5 m from the face, the distance at which this robot's upper body
# stays off the wall unless an arm reaches out (the thesis' 0.35 m is its own robot's), so the
# feet can make no step towards it: the left sole already stands at the clearance. The push:
# 15 N s 0.3 s after the start of the double support that follows the fourth step, towards the wall: the
# hand touches the wall three times (7.2, 9.3 and 10.8 s; QP1 asks at most 2 N, the touches
# and the arm held out do the work) and the walk lands every step; with hand_contact: off the
# left forearm hits the wall at 7.0 s (a fall). docs/hand.md sec. 10 has the figure and the command
# (tools/hand_experiments.py --only fig56) that measures every distance and time, hand on and off.
description: Walking in place, the wall 0.60 m away (0-step recovery), pushed 15 N s towards it 0.3 s after a double support began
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
    force: 150                   # [N] for 0.1 s: 15 N s
    duration: 0.1
controller:
  type: walking_lqr
  planner: mpc
  stabilizer: id_qp
  hand_contact: on
