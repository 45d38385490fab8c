# pushsim robot description of our humanoid (engine/scenario/robot_description.hpp), read
# from beside humanoid.urdf. Every value here is also the default a URDF without a
# robot.yaml gets, so nothing changes for this robot; a new robot names its own.
postures: postures.yaml   # the named postures (stand, one_foot_left, ...)
feet:                     # frames at the sole centres, z out of the sole
  left: {frame: l_sole}
  right: {frame: r_sole}
hands:                    # the frames that reach for wall contacts
  left: {frame: l_palm}
  right: {frame: r_palm}
trunk: chest              # the frame the arms start from
joint_groups:             # "@legs" in a per-joint parameter map sets all of them
  legs: ["*_hip_*", "*_knee", "*_ankle_*"]
  torso: ["torso_*"]
  arms: ["*_shoulder_*", "*_elbow", "*_wrist_*"]
