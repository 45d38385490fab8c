# JVRC-1 (assets/jvrc1, issue 17) walking in place for 10 s under the walking stack of our
# humanoid (thesis Fig. 4.4: ZMP preview, whole-body IK and feed-forward, LQR gain library;
# docs/walking.md). It starts from `stand_centered`, the posture `pushsim pose` computed with
# the CoM over the middle of the soles (docs/robots.md). No wall.
description: JVRC-1 walking in place, 8 steps, no wall
robot:
  urdf: ../assets/jvrc1/urdf/jvrc1.urdf
  posture: stand_centered
world:
  wall: {enabled: false}
duration: 10.0
gait:
  pattern: in_place
  steps: 8
  single_support: 0.8
  double_support: 0.2
  start: 0.5
controller:
  type: walking_lqr
