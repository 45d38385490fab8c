# A fault the robot does not survive: standing under LQR-momentum on ice (the friction under
# both soles 0.05 times the ground's from 1.0 s), pushed sideways with 8 N s at 1.2 s. On the
# ground's friction the soles hold and the CoM moves 6 mm; on ice they slide 0.26 and 0.39 m
# and the robot falls: the LQR assumes soles that stick (thesis eq. 3.7's contact constraint).
description: Standing on ice, pushed sideways 8 N s (a fall)
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall: {enabled: false}
duration: 4.0
pushes:
  - name: side
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [0.0, 1.0, 0.0]
    start: 1.2                   # [s]
    profile: constant
    force: 80                    # [N], 8 N s
    duration: 0.1                # [s]
faults:
  - {name: ice_left, type: friction, foot: left, friction: 0.05, start: 1.0}
  - {name: ice_right, type: friction, foot: right, friction: 0.05, start: 1.0}
controller:
  type: lqr_momentum
