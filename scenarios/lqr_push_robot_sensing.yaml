# The thesis' torso pushes with the robot's joint sensing (thesis sec. 2.1): potentiometer
# noise, finite-difference velocities and 25 Hz Butterworth filters on both, which add lag to
# the 1 kHz LQR law. The design's sampled check runs through that sensing chain and rejects the
# default R_acc = 1e-5 (spectral radius 1.04, a 12 Hz mode); R_acc = 2e-4 slows the light links
# enough (docs/lqr.md). The contact wrench guard works from the sensed state, whose velocities
# are noisy here; with its acceleration metric (the default) it recovers more than the
# measured-CoP ankle clamp (maxpush 20.0 / 15.8 / 22.1 / 22.0 N s against 12.2 / 14.1 / 11.9 /
# 11.5 with wrench_guard: 0). Posture, pushes and wall as lqr_push_double_support.yaml, with
# 6 N s from behind and then from the front.
description: Torso pushes (6 N s from behind and in front) through the robot's joint sensing, LQR-momentum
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
    force: 60                    # [N]
    duration: 0.1                # [s]
  - name: from_the_front
    link: chest
    point: [0.0, 0.0, 0.2]
    direction: [-1.0, 0.0, 0.0]
    start: 4.0
    profile: constant
    force: 60
    duration: 0.1
controller:
  type: lqr_momentum
  R_acc: 2e-4
actuation:
  sensing: robot
