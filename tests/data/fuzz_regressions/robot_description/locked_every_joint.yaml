locked_joints: ["*"]
