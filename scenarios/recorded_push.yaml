# A recorded force profile (scenarios/data/torso_impact.csv, 2 kHz samples with a moving
# application point) resampled to the 1 kHz physics rate.
description: Recorded chest impact towards the wall
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
world:
  contact_points:
    grid: {along: [-0.4, 0.4, 5], height: [0.7, 1.3, 4]}
duration: 4.0
pushes:
  - name: recorded_impact
    link: chest
    start: 1.0
    profile: recorded
    file: data/torso_impact.csv
    scale: 1.0
controller:
  type: pd_posture
  kp: {"*": 300, "*_hip_*": 800, "*_knee": 800, "*_ankle_*": 600, "torso_*": 500,
       "*_wrist_*": 10, "*_elbow": 60, "*_shoulder_*": 100}
  kd: {"*": 10, "*_hip_*": 30, "*_knee": 30, "*_ankle_*": 20, "torso_*": 20,
       "*_wrist_*": 0.2, "*_elbow": 2, "*_shoulder_*": 4}
