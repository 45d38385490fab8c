# Upper-body disturbance (thesis sec. 3.5.2), frontal plane: the 10 kg chest mass swings with
# the torso roll joint, 0.1 rad at 0.5 Hz, under LQR-momentum.
description: 10 kg on the torso, torso_aa 0.1 rad sinusoid at 0.5 Hz, LQR-momentum
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
  payloads:
    - {link: chest, mass: 10.0, position: [0.0, 0.0, 0.2]}
world:
  wall: {enabled: false}
duration: 12.0
motions:
  - {joint: torso_aa, amplitude: 0.1, frequency: 0.5, start: 1.0}
controller:
  type: lqr_momentum
