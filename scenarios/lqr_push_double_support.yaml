# Thesis Fig. 3.4 in our simulator: the full humanoid in double support under LQR-momentum is
# pushed on the torso with 150 N for 0.1 s (15 N s) from behind, then with 150 N for 0.1 s
# from the front.
# Posture stand_centered, not stand: in `stand` the CoM is over the ankles, only 0.07 m in front
# of the heel edge (0.15 m behind the toes), so the capture-point bound backwards is 15.5 N s
# and LQR-momentum recovered only about 12 N s from the front. stand_centered puts the CoM over
# the centre of the support polygon, 0.11 m from the heel and the toe edges (bound 24.4 N s
# both ways), which trades forward room for backward room and lets the 15 N s push from the
# front be recovered too (measured margins: docs/lqr.md).
# The wall is off so that nothing but the feet can help. `pushsim maxpush` on this file
# finds the largest impulse per direction.
description: Double-support torso pushes (15 N s from behind and in front), LQR-momentum
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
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
    force: 150
    duration: 0.1
controller:
  type: lqr_momentum
  # a sideways push that both feet cannot hold lifts the far foot: the robot catches it on the
  # other foot with one-foot gains, puts the foot back and shifts back (docs/lqr.md)
  one_foot_recovery: 1
