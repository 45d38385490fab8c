hands:
  left: {frame: l_grip, link: l_wrist_aa_link, position: [.nan, 0, 0]}
