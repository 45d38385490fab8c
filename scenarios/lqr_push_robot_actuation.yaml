# The whole robot-side chain of thesis ch. 2 under LQR-momentum: the 5 kHz onboard torque loop
# of eq. 2.2 (valve and piston model, each joint's plant sized to its effort limit) and the
# robot's joint sensing (potentiometer noise, finite-difference velocities, 25 Hz Butterworth
# filters). R_acc as lqr_push_robot_sensing.yaml, whose sampled check and guard choice apply
# here too. Posture and wall as lqr_push_double_support.yaml; 10 N s from behind, then from
# the front (maxpush of this chain: 19.8 / 17.2 / 22.5 / 21.2 N s, docs/actuation.md).
description: Torso pushes (10 N s from behind and in front) through the eq. 2.2 torque loop and the robot's joint sensing, LQR-momentum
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
    force: 100                   # [N]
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
  R_acc: 2e-4
actuation:
  loop: eq2_2
  sensing: robot
