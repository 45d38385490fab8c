# A fault the robot survives (issue 18's faults): standing under LQR-momentum, the right knee's
# actuator gives no torque for 0.1 s. The knee sags, the other joints hold the posture, and the
# knee takes its load again when its torque comes back: the CoM moves by about 3 mm. With
# `duration: 0.5` the knee folds and the robot falls (tests/app/runner/fault_injector_test.cpp
# checks both). The fault is the log's column fault_knee and summary.json's faults[0].
description: The right knee's torque lost for 0.1 s while standing (survived)
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand_centered
world:
  wall: {enabled: false}
duration: 4.0
faults:
  - name: knee
    type: torque_loss
    joint: r_knee
    start: 1.0                   # [s]
    duration: 0.1                # [s]
controller:
  type: lqr_momentum
