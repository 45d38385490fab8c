# Thesis Fig. 3.4 in our simulator: the full humanoid in double support under LQR-momentum is
# pushed on the torso with 150 N for 0.1 s (15 N s) from behind, then with 100 N for 0.1 s
# (10 N s) from the front. Backwards our feet give less room than the thesis' robot: the
# capture-point bound is 15.5 N s, and LQR-momentum recovers about 12 N s (docs/lqr.md), so the
# thesis' 15 N s from the front is out of reach here.
# The wall is off so that nothing but the feet can help. `pushsim maxpush` on this file
# finds the largest impulse per direction.
description: Double-support torso pushes (15 N s from behind and in front), LQR-momentum
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
world:
  wall: {enabled: false}
duration: 7.0
pushes:
  - name: from_behind
    link: chest
    point: [0.0, 0.0, 0.2]       # chest centre line, 0.2 m above the waist [m]
    direction: [1.0, 0.0, 0.0]
    start: 1.0
    profile: constant
    force: 150                   # [N]
    duration: 0.1                # [s]
  - name: from_the_front
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [-1.0, 0.0, 0.0]
    start: 4.0
    profile: constant
    force: 100
    duration: 0.1
controller:
  type: lqr_momentum
