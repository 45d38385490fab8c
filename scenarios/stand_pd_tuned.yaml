# Stand still for 10 s under the independent-joint PD with gravity compensation (pd_posture),
# tuned for pushes: stand.yaml's stiffness with 0.6 of its damping. The joint-PD baseline of
# docs/lqr.md's maxpush comparison (same posture as lqr_stand.yaml); of stand.yaml's gains
# scaled (kp, kd) x (0.5, 0.5), (0.75, 0.75), (1.5, 1), (2, 1), (1, 0.5), (1, 0.6), (1, 0.75),
# (1, 2), (2, 2), (3, 3), and stiffer or softer ankles, hips and legs, this one recovered the
# most in all four directions; the stiffer ones fell while standing.
description: Double-support standing, joint PD with gravity compensation tuned for pushes
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
duration: 10.0
controller:
  type: pd_posture
  kp: {"*": 300, "*_hip_*": 800, "*_knee": 800, "*_ankle_*": 600, "torso_*": 500,
       "*_wrist_*": 10, "*_elbow": 60, "*_shoulder_*": 100}
  kd: {"*": 6, "*_hip_*": 18, "*_knee": 18, "*_ankle_*": 12, "torso_*": 12,
       "*_wrist_*": 0.12, "*_elbow": 1.2, "*_shoulder_*": 2.4}
