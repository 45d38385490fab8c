feet:
  left: {frame: l_sole, link: l_foot, position: [0, 0, 0], sole: [1e308, 1e308]}
