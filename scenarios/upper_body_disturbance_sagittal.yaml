# Upper-body disturbance (thesis sec. 3.5.2): a 10 kg mass on the chest swings with the torso
# pitch joint, 0.1 rad at 0.8 Hz (the fastest sagittal motion the thesis balanced), while
# LQR-momentum keeps the robot standing and tracks the moving reference.
description: 10 kg on the torso, torso_fe 0.1 rad sinusoid at 0.8 Hz, LQR-momentum
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
  payloads:
    - {link: chest, mass: 10.0, position: [0.0, 0.0, 0.2]}
world:
  wall: {enabled: false}
duration: 12.0
motions:
  - {joint: torso_fe, amplitude: 0.1, frequency: 0.8, start: 1.0}
controller:
  type: lqr_momentum
