# JVRC-1 (assets/jvrc1, issue 17) standing still for 10 s: the second robot's baseline.
# Its robot.yaml beside the URDF resolves the package:// meshes, locks the fingers and
# gives the sole frames and boxes; the joint names are the URDF's (upper case).
description: JVRC-1 double-support standing, no disturbance
robot:
  urdf: ../assets/jvrc1/urdf/jvrc1.urdf
  posture: stand
duration: 10.0
world:
  wall: {enabled: false}
controller:
  type: pd_posture
  kp: {"*": 300, "*_HIP_*": 800, "*_KNEE": 800, "*_ANKLE_*": 600, "WAIST_*": 500, "NECK_*": 50,
       "*_WRIST_*": 10, "*_ELBOW_*": 60, "*_SHOULDER_*": 100}
  kd: {"*": 10, "*_HIP_*": 30, "*_KNEE": 30, "*_ANKLE_*": 20, "WAIST_*": 20, "NECK_*": 2,
       "*_WRIST_*": 0.2, "*_ELBOW_*": 2, "*_SHOULDER_*": 4}
