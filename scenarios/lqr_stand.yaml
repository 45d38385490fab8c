# Double-support standing under the LQR-momentum controller (thesis ch. 3), no disturbance.
description: Double-support standing, LQR-momentum
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
duration: 10.0
controller:
  type: lqr_momentum
