# Single-support balancing (thesis sec. 3.5.3): standing on the left foot under LQR-momentum,
# the robot is pushed sideways on the torso. The gains are designed for the one-foot contact.
description: Single-support torso push, LQR-momentum on the left foot
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: one_foot_left
world:
  wall: {enabled: false}
duration: 5.0
pushes:
  - name: sideways
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [0.0, -1.0, 0.0]
    start: 1.0
    profile: constant
    force: 50                    # [N]
    duration: 0.1                # 5 N s [s]
controller:
  type: lqr_momentum
