# The robot stands beside a wall (thesis Fig. 5.1 set-up) and is pushed on the chest
# towards it. Candidate hand-contact points on the wall are drawn as spheres.
description: Chest push towards the wall beside the robot
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
world:
  dt: 0.001
  wall:
    position: [0.0, 0.65, 1.0]   # centre; its face is at y = 0.6 m
    size: [4.0, 0.1, 2.0]
    friction: 1.0
  contact_points:
    grid: {along: [-0.4, 0.4, 5], height: [0.7, 1.3, 4], friction: 0.8}
duration: 5.0
pushes:
  - name: chest_towards_wall
    link: chest
    point: [0.0, -0.12, 0.2]     # right side of the chest [m]
    direction: [0.0, 1.0, 0.0]   # towards the wall
    start: 1.0
    profile: half_sine
    force: 70                    # peak [N]
    duration: 0.1
controller:
  type: lqr_momentum             # contact-consistent full-dynamics LQR, default costs (docs/lqr.md)
