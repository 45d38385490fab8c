trunk: chest
feet_typo: {left: {frame: l_sole}}
