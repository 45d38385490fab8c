# pushsim named postures of JVRC-1 (engine/scenario/posture_file.hpp), the fingers locked
# (robot.yaml). World frame: z up, x forward, y left; the ground is z = 0. Units: m, rad.
# stand: knees bent 0.7 rad, hips -0.26 rad and ankles -0.44 rad so that the soles are flat;
# the base height puts the sole frames (robot.yaml feet) on z = 0: 0.389 m thigh and 0.357 m
# shank (with their x offsets -0.02 and 0.04 m) and the sole 0.1077 m below the ankle.
postures:
  stand:
    support: [left, right]
    base_position: [0.0, 0.0, 0.8288012349]
    base_orientation: [1.0, 0.0, 0.0, 0.0]  # [w, x, y, z]
    joints:
      R_HIP_P: -0.26
      R_HIP_R: 0
      R_HIP_Y: 0
      R_KNEE: 0.7
      R_ANKLE_R: 0
      R_ANKLE_P: -0.44
      L_HIP_P: -0.26
      L_HIP_R: 0
      L_HIP_Y: 0
      L_KNEE: 0.7
      L_ANKLE_R: 0
      L_ANKLE_P: -0.44
      WAIST_Y: 0
      WAIST_P: 0
      WAIST_R: 0
      NECK_Y: 0
      NECK_R: 0
      NECK_P: 0
      R_SHOULDER_P: 0
      R_SHOULDER_R: 0
      R_SHOULDER_Y: 0
      R_ELBOW_P: -0.3
      R_ELBOW_Y: 0
      R_WRIST_R: 0
      R_WRIST_Y: 0
      L_SHOULDER_P: 0
      L_SHOULDER_R: 0
      L_SHOULDER_Y: 0
      L_ELBOW_P: -0.3
      L_ELBOW_Y: 0
      L_WRIST_R: 0
      L_WRIST_Y: 0
  stand_centered:
    # written by pushsim pose (knee bend 0.7000 rad, width 0.1920 m, seed stand): soles flat on z = 0, CoM over their midpoint
    # CoM in world [m]: [0.000000, 0.000000, 0.862177]
    # l_sole in world [m]: [0.000000, 0.096000, 0.000000]
    # r_sole in world [m]: [0.000000, -0.096000, 0.000000]
    support: [left, right]
    base_position: [-0.025561400608741038, 0, 0.8296390661871091]
    base_orientation: [1, 0, 0, 0]  # [w, x, y, z]
    joints:
      R_HIP_P: -0.3012337368218409
      R_HIP_R: 0
      R_HIP_Y: 0
      R_KNEE: 0.6999999999999995
      R_ANKLE_R: 0
      R_ANKLE_P: -0.3987662631781586
      L_HIP_P: -0.30123373682184135
      L_HIP_R: 0
      L_HIP_Y: 0
      L_KNEE: 0.7000000000000004
      L_ANKLE_R: 0
      L_ANKLE_P: -0.398766263178159
      WAIST_Y: 0
      WAIST_P: 0
      WAIST_R: 0
      NECK_Y: 0
      NECK_R: 0
      NECK_P: 0
      R_SHOULDER_P: 0
      R_SHOULDER_R: 0
      R_SHOULDER_Y: 0
      R_ELBOW_P: -0.3
      R_ELBOW_Y: 0
      R_WRIST_R: 0
      R_WRIST_Y: 0
      L_SHOULDER_P: 0
      L_SHOULDER_R: 0
      L_SHOULDER_Y: 0
      L_ELBOW_P: -0.3
      L_ELBOW_Y: 0
      L_WRIST_R: 0
      L_WRIST_Y: 0
