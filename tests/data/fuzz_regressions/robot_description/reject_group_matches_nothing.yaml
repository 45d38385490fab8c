joint_groups:
  legs: ["*_nothing_*"]
