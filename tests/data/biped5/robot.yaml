# pushsim robot description of the test biped (engine/scenario/robot_description.hpp): its
# own sole frame names, no hands.
postures: postures.yaml
feet:
  left: {frame: left_sole}
  right: {frame: right_sole}
trunk: pelvis
