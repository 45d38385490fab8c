# Named postures of the test biped (engine/scenario/posture_file.hpp); soles flat on z = 0:
# base height = 0.05 (hip) + 2 * 0.35 cos(0.3) (thigh, shin) + 0.05 (sole) m.
postures:
  stand:
    support: [left, right]
    base_position: [0.0, 0.0, 0.7687355424]
    base_orientation: [1.0, 0.0, 0.0, 0.0]
    joints:
      left_hip_yaw: 0.0
      left_hip_roll: 0.0
      left_hip_pitch: -0.3
      left_knee: 0.6
      left_ankle_pitch: -0.3
      right_hip_yaw: 0.0
      right_hip_roll: 0.0
      right_hip_pitch: -0.3
      right_knee: 0.6
      right_ankle_pitch: -0.3
