# One-foot recovery (docs/lqr.md): 26 N s on the chest from the right, then the same from the
# left, each more than both feet can hold (about 22.7 N s). LQR-momentum lifts the far foot,
# catches the push on the other with one-foot gains designed at a posture over that foot,
# puts the foot back down and shifts back over both feet (thesis sec. 4.3-4.4).
# The ctl_support_phase and ctl_stance_foot columns of log.csv show the phases.
description: Sideways torso pushes of 26 N s caught on one foot, LQR-momentum with one-foot recovery
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall: {enabled: false}
duration: 8.0
pushes:
  - name: from_the_right
    link: chest
    point: [0.0, 0.0, 0.2]       # chest centre line, 0.2 m above the waist [m]
    direction: [0.0, 1.0, 0.0]
    start: 1.0
    profile: constant
    force: 260                   # [N]
    duration: 0.1                # [s]
  - name: from_the_left
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [0.0, -1.0, 0.0]
    start: 4.5
    profile: constant
    force: 260
    duration: 0.1
controller:
  type: lqr_momentum
  one_foot_recovery: 1
