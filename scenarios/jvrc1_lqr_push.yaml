# JVRC-1 (assets/jvrc1, issue 17) in double support under LQR-momentum, pushed on the chest
# with 100 N for 0.1 s (10 N s) from behind, then from the front. The wall is off so that
# nothing but the feet can help; `pushsim maxpush` on this file finds the largest impulse
# per direction (docs/robots.md).
description: JVRC-1 double-support chest pushes (10 N s from behind and in front), LQR-momentum
robot:
  urdf: ../assets/jvrc1/urdf/jvrc1.urdf
  posture: stand
world:
  wall: {enabled: false}
duration: 7.0
pushes:
  - name: from_behind
    link: WAIST_R_S
    point: [0.0, 0.0, 0.2]       # 0.2 m above the waist joints [m]
    direction: [1.0, 0.0, 0.0]
    start: 1.0
    profile: constant
    force: 100                   # [N]
    duration: 0.1                # [s]
  - name: from_the_front
    link: WAIST_R_S
    point: [0.0, 0.0, 0.2]
    direction: [-1.0, 0.0, 0.0]
    start: 4.0
    profile: constant
    force: 100
    duration: 0.1
controller:
  type: lqr_momentum
