# Stand still for 10 s, no push: the baseline every controller must pass.
description: Double-support standing, no disturbance
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
duration: 1e400
controller:
  type: pd_posture
  kp: {"*": 300, "*_hip_*": 800, "*_knee": 800, "*_ankle_*": 600, "torso_*": 500,
       "*_wrist_*": 10, "*_elbow": 60, "*_shoulder_*": 100}
  kd: {"*": 10, "*_hip_*": 30, "*_knee": 30, "*_ankle_*": 20, "torso_*": 20,
       "*_wrist_*": 0.2, "*_elbow": 2, "*_shoulder_*": 4}
